#include "harness/sim/grid_world.h"

#include "formation/planning/grid_traversal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harness {

GridWorld::GridWorld(const formation::OccupancyMap& map)
    : geometry_(map.geometry),
      occupied_(map.cells.size(), 0),
      occupied_in_block_(map.geometry.width, map.geometry.height) {
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    if (map.cells[i] != formation::CellOccupancy::kOccupied) continue;
    occupied_[i] = 1;
    occupied_in_block_.count(geometry_.from_linear(i), +1);
  }
}

double GridWorld::ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world,
                                 double max_range_m) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double r = geometry_.resolution_m;
  // A ray that starts outside the map enters it first (slab intersection, in metres).
  const Eigen::Vector2d low = geometry_.origin_world_m;
  const Eigen::Vector2d high = low + r * Eigen::Vector2d(geometry_.width, geometry_.height);
  double t_enter = 0.0, t_exit = max_range_m;
  for (int axis = 0; axis < 2; ++axis) {
    const double d = direction_world[axis], o = origin_world_m[axis];
    if (std::abs(d) < 1e-15) {
      if (o < low[axis] || o >= high[axis]) return kInfinity;
      continue;
    }
    double t0 = (low[axis] - o) / d, t1 = (high[axis] - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t_enter > t_exit) return kInfinity;
  // Nudge the entry point inside the map, so the first cell is the one entered.
  const double nudge = t_enter > 0.0 ? 1e-9 : 0.0;
  const Eigen::Vector2d entry = origin_world_m + (t_enter + nudge) * direction_world;
  const double length = t_exit - t_enter - nudge;
  double hit = kInfinity;  // from the entry point [m]
  formation::traverse_marked_blocks(
      geometry_.origin_world_m, r, formation::BlockCounts::kBlockCells, entry, direction_world, length,
      [&](const formation::CellIndex& block) { return occupied_in_block_.walk(block, formation::BlockWalk::kStop); },
      [&](const formation::CellIndex& c, double t_m) {
        if (!geometry_.contains(c)) return false;
        if (occupied_[geometry_.linear(c)] == 0) return true;
        hit = t_m;
        return false;
      });
  hit += t_enter + nudge;
  // A hit computed from a nudged entry at the map's edge is the edge itself.
  return hit <= max_range_m ? (t_enter > 0.0 && hit - t_enter < 2e-9 ? t_enter : hit) : kInfinity;
}

}  // namespace harness
