#pragma once

#include <vector>

#include <Eigen/Core>

namespace harness {

/// A person as a vertical cylinder walking a scripted polyline at constant speed, then
/// standing at its end (or walking it back and forth when `back_and_forth`).
struct WalkingPerson {
  std::vector<Eigen::Vector2d> waypoints_world_m;  ///< at least one
  double speed_mps = 1.0;                          ///< > 0
  double radius_m = 0.25;                          ///< > 0
  double start_time_s = 0.0;                       ///< stands at the first waypoint before
  bool back_and_forth = false;

  /// Where the person's centre is at time `t_s` [m].
  Eigen::Vector2d position_at(double t_s) const;
};

/// Distance along a unit ray from `origin` to a circle's boundary, or +inf when the ray
/// misses it; 0 when the origin lies inside [m].
double ray_circle_distance_m(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                             const Eigen::Vector2d& centre, double radius_m);

}  // namespace harness
