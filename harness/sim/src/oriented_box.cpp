#include "harness/sim/oriented_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harness {

double OrientedBox::ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // The slab test in the box's frame.
  const Eigen::Vector2d o = T_world_box.inverse_transform_point(origin_world_m);
  const Eigen::Vector2d d = T_world_box.rotate_to_child(direction_world);
  const Eigen::Vector2d half(0.5 * length_m, 0.5 * width_m);
  double t_near = -kInfinity, t_far = kInfinity;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-15) {
      if (std::abs(o[axis]) > half[axis]) return kInfinity;
      continue;
    }
    double t0 = (-half[axis] - o[axis]) / d[axis], t1 = (half[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_far < 0.0) return kInfinity;
  return std::max(t_near, 0.0);
}

}  // namespace harness
