#include "harness/scenario/observation_spec.h"

namespace harness {

bool Zone::contains(const Eigen::Vector2d& p) const {
  bool inside = false;
  const std::size_t n = polygon_world_m.size();
  for (std::size_t k = 0, j = n - 1; k < n; j = k++) {
    const Eigen::Vector2d& a = polygon_world_m[k];
    const Eigen::Vector2d& b = polygon_world_m[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace harness
