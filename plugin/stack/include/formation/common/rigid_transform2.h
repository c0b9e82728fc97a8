#pragma once

#include <Eigen/Core>

#include "formation/common/pose2.h"

namespace formation {

/// T_A_B of a Pose2 with its rotation matrix evaluated once, for loops that map many
/// points or vectors: the same arithmetic as Pose2's own methods (so the same bits),
/// without a sine and a cosine per point.
class RigidTransform2 {
 public:
  explicit RigidTransform2(const Pose2& T_A_B) : R_A_B_(T_A_B.rotation()), translation_m_(T_A_B.translation_m) {}

  /// Maps a point p_B (in B) to p_A [m].
  Eigen::Vector2d transform_point(const Eigen::Vector2d& p_B) const { return translation_m_ + R_A_B_ * p_B; }
  /// Maps a point p_A (in A) to p_B [m].
  Eigen::Vector2d inverse_transform_point(const Eigen::Vector2d& p_A) const {
    return R_A_B_.transpose() * (p_A - translation_m_);
  }
  /// Rotates a free vector from B to A; units unchanged.
  Eigen::Vector2d rotate_to_parent(const Eigen::Vector2d& v_B) const { return R_A_B_ * v_B; }

 private:
  Eigen::Matrix2d R_A_B_;
  Eigen::Vector2d translation_m_;
};

}  // namespace formation
