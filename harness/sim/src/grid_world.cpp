#include "harness/sim/grid_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harness {

GridWorld::GridWorld(const formation::OccupancyMap& map)
    : geometry_(map.geometry), occupied_(map.cells.size(), 0) {
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    occupied_[i] = map.cells[i] == formation::CellOccupancy::kOccupied ? 1 : 0;
  }
}

double GridWorld::ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world,
                                 double max_range_m) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double r = geometry_.resolution_m;
  // Work in cell units.
  const Eigen::Vector2d p = (origin_world_m - geometry_.origin_world_m) / r;
  const double max_t = max_range_m / r;
  const double width = geometry_.width, height = geometry_.height;
  // Enter the grid first if the ray starts outside it (slab intersection).
  double t_enter = 0.0, t_exit = max_t;
  for (int axis = 0; axis < 2; ++axis) {
    const double d = direction_world[axis], o = p[axis], size = axis == 0 ? width : height;
    if (std::abs(d) < 1e-15) {
      if (o < 0.0 || o >= size) return kInfinity;
      continue;
    }
    double t0 = (0.0 - o) / d, t1 = (size - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t_enter > t_exit) return kInfinity;
  const Eigen::Vector2d start = p + t_enter * direction_world;
  int x = std::clamp(static_cast<int>(std::floor(start.x())), 0, geometry_.width - 1);
  int y = std::clamp(static_cast<int>(std::floor(start.y())), 0, geometry_.height - 1);
  const int step_x = direction_world.x() > 0.0 ? 1 : -1, step_y = direction_world.y() > 0.0 ? 1 : -1;
  const auto next_boundary = [&](double position, double d, int cell) {
    if (std::abs(d) < 1e-15) return kInfinity;
    const double boundary = d > 0.0 ? cell + 1.0 : cell;
    return (boundary - position) / d;
  };
  double t_max_x = t_enter + next_boundary(start.x(), direction_world.x(), x);
  double t_max_y = t_enter + next_boundary(start.y(), direction_world.y(), y);
  const double t_delta_x = std::abs(direction_world.x()) < 1e-15 ? kInfinity : 1.0 / std::abs(direction_world.x());
  const double t_delta_y = std::abs(direction_world.y()) < 1e-15 ? kInfinity : 1.0 / std::abs(direction_world.y());
  double t = t_enter;
  while (t <= t_exit) {
    if (occupied_[static_cast<std::size_t>(y) * geometry_.width + static_cast<std::size_t>(x)]) return t * r;
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += t_delta_x;
      x += step_x;
    } else {
      t = t_max_y;
      t_max_y += t_delta_y;
      y += step_y;
    }
    if (x < 0 || y < 0 || x >= geometry_.width || y >= geometry_.height) return kInfinity;
  }
  return kInfinity;
}

}  // namespace harness
