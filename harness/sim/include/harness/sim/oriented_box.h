#pragma once

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/robot/footprint.h"

namespace harness {

/// A rectangle of `length_m` x `width_m` centred on the origin of frame T_world_box, its
/// length along the frame's x axis: a robot's footprint.
struct OrientedBox {
  formation::Pose2 T_world_box;
  double length_m = 0.0;
  double width_m = 0.0;

  /// Distance along a unit ray from `origin` to the box's boundary, or +inf when the ray
  /// misses it; 0 when the origin lies inside [m].
  double ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world) const;
};

/// `footprint` placed at T_world_box.
inline OrientedBox place(const formation::Footprint& footprint, const formation::Pose2& T_world_box) {
  return OrientedBox{T_world_box, footprint.length_m, footprint.width_m};
}

}  // namespace harness
