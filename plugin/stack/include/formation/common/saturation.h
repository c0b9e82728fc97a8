#pragma once

#include <Eigen/Core>

namespace formation {

/// A vector after norm saturation, and whether the bound was hit.
struct SaturatedVector {
  Eigen::Vector2d value = Eigen::Vector2d::Zero();
  bool saturated = false;
};

/// Scales `vector` down so that its norm is at most `max_norm` (same units as the vector),
/// keeping its direction. A non-finite vector saturates to zero (it carries no usable
/// direction), flagged as saturated. `max_norm` must be >= 0.
inline SaturatedVector saturate_norm(const Eigen::Vector2d& vector, double max_norm) {
  if (!vector.allFinite()) return {Eigen::Vector2d::Zero(), true};
  const double norm = vector.norm();
  if (norm <= max_norm) return {vector, false};
  return {vector * (max_norm / norm), true};
}

}  // namespace formation
