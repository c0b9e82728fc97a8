#include "harness/sim/grid_world.h"

#include "formation/planning/grid_traversal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harness {

GridWorld::GridWorld(const formation::OccupancyMap& map)
    : geometry_(map.geometry), occupied_(map.cells.size(), 0) {
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    occupied_[i] = map.cells[i] == formation::CellOccupancy::kOccupied ? 1 : 0;
  }
  block_columns_ = (geometry_.width + kBlockCells - 1) / kBlockCells;
  block_rows_ = (geometry_.height + kBlockCells - 1) / kBlockCells;
  block_occupied_.assign(static_cast<std::size_t>(block_columns_) * block_rows_, 0);
  for (int y = 0; y < geometry_.height; ++y) {
    for (int x = 0; x < geometry_.width; ++x) {
      if (occupied({x, y})) block_occupied_[(y / kBlockCells) * block_columns_ + x / kBlockCells] = 1;
    }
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
      geometry_.origin_world_m, r, kBlockCells, entry, direction_world, length,
      [&](const formation::CellIndex& block) {
        if (block.x < 0 || block.y < 0 || block.x >= block_columns_ || block.y >= block_rows_) {
          return formation::BlockWalk::kStop;
        }
        return block_occupied_[block.y * block_columns_ + block.x] == 0 ? formation::BlockWalk::kSkip
                                                                        : formation::BlockWalk::kCells;
      },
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
