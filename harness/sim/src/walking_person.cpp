#include "harness/sim/walking_person.h"

#include <cmath>
#include <limits>

namespace harness {

Eigen::Vector2d WalkingPerson::position_at(double t_s) const {
  const std::vector<Eigen::Vector2d>& w = waypoints_world_m;
  if (w.size() == 1 || t_s <= start_time_s) return w.front();
  double length = 0.0;
  for (std::size_t k = 1; k < w.size(); ++k) length += (w[k] - w[k - 1]).norm();
  if (length <= 0.0) return w.front();
  double s = (t_s - start_time_s) * speed_mps;  // distance walked
  if (back_and_forth) {
    s = std::fmod(s, 2.0 * length);
    if (s > length) s = 2.0 * length - s;
  } else if (s >= length) {
    return w.back();
  }
  for (std::size_t k = 1; k < w.size(); ++k) {
    const double leg = (w[k] - w[k - 1]).norm();
    if (s <= leg && leg > 0.0) return w[k - 1] + (s / leg) * (w[k] - w[k - 1]);
    s -= leg;
  }
  return w.back();
}

double ray_circle_distance_m(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                             const Eigen::Vector2d& centre, double radius_m) {
  const Eigen::Vector2d to_centre = centre - origin;
  const double c = to_centre.squaredNorm() - radius_m * radius_m;
  if (c <= 0.0) return 0.0;
  const double b = to_centre.dot(direction);
  const double discriminant = b * b - c;
  if (b <= 0.0 || discriminant < 0.0) return std::numeric_limits<double>::infinity();
  return b - std::sqrt(discriminant);
}

}  // namespace harness
