#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"

namespace formation {

/// A rectangular footprint centred on the robot's origin (robot frame: x forward, y left).
/// A robot's own is RobotModel::footprint; the braking limit and the verifier read that one.
struct Footprint {
  double length_m = 0.0;  ///< along x [m], > 0
  double width_m = 0.0;   ///< along y [m], > 0

  /// Whether `p_footprint_m` (the footprint's own frame, centred on it, m) lies under the
  /// footprint, its edges included.
  bool covers(const Eigen::Vector2d& p_footprint_m) const {
    return std::abs(p_footprint_m.x()) <= 0.5 * length_m && std::abs(p_footprint_m.y()) <= 0.5 * width_m;
  }
  /// Radius of the circle round the footprint [m]: a centre farther than this from a
  /// point cannot touch it, whatever the heading.
  double circumradius_m() const { return 0.5 * std::hypot(length_m, width_m); }
  /// Radius of the largest circle inside it [m]: the narrowest gap it can pass is twice this.
  double inscribed_radius_m() const { return 0.5 * std::min(length_m, width_m); }
};

/// Appends points along the outline of `footprint` placed at T_frame_footprint (m, in that
/// frame), corners included, no more than `spacing_m` (> 0) apart, edge by edge from the
/// front left corner.
void append_footprint_outline(const Pose2& T_frame_footprint, const Footprint& footprint, double spacing_m,
                              std::vector<Eigen::Vector2d>* points_m);

}  // namespace formation
