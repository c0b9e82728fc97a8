#pragma once

#include <Eigen/Core>

#include "formation/common/pose2.h"

namespace harness {

/// A rectangle of `length_m` x `width_m` centred on the origin of frame T_world_box, its
/// length along the frame's x axis: a robot's footprint.
struct OrientedBox {
  formation::Pose2 T_world_box;
  double length_m = 0.51;
  double width_m = 0.50;

  /// Distance along a unit ray from `origin` to the box's boundary, or +inf when the ray
  /// misses it; 0 when the origin lies inside [m].
  double ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world) const;
};

}  // namespace harness
