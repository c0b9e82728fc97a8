#include "formation/planning/local_obstacle_map.h"

#include <limits>

#include "formation/planning/grid_traversal.h"
#include "formation/planning/scan_rays.h"

namespace formation {

LocalObstacleMap::LocalObstacleMap(int size_cells, double resolution_m, const InflationProfile& inflation)
    : window_(size_cells, resolution_m),
      field_(inflation, resolution_m, window_.slot_count()),
      occupied_(window_.slot_count(), 0) {}

void LocalObstacleMap::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* changed) {
  if (!window_.contains(c)) return;
  std::uint8_t& state = occupied_[window_.slot(c)];
  if ((state != 0) == occupied) return;
  state = occupied ? 1 : 0;
  field_.spread(
      c, occupied,
      [this](const CellIndex& n) { return window_.contains(n) ? window_.slot(n) : InflationField::kNoSlot; },
      changed);
}

void LocalObstacleMap::move_to(const CellIndex& min_cell, std::vector<CellIndex>* changed,
                               std::vector<CellIndex>* entered) {
  const CellIndex old_min = window_.min_cell();
  if (old_min == min_cell) return;
  const int n = window_.size();
  RollingWindow next = window_;
  next.set_min_cell(min_cell);
  // Forget the occupied cells that leave, while they are still inside the old window, so
  // the counts of the cells that stay lose their contribution.
  std::vector<CellIndex> leaving_flips;
  for (int y = old_min.y; y < old_min.y + n; ++y) {
    for (int x = old_min.x; x < old_min.x + n; ++x) {
      const CellIndex c{x, y};
      if (!next.contains(c) && occupied(c)) set_occupied(c, false, &leaving_flips);
    }
  }
  // The slots of the cells that left now hold the cells that enter: they are free, and
  // grown into by the obstacles that stayed.
  window_ = next;
  const std::size_t first_entered = entered->size();
  for (int y = min_cell.y; y < min_cell.y + n; ++y) {
    for (int x = min_cell.x; x < min_cell.x + n; ++x) {
      const CellIndex c{x, y};
      if (x >= old_min.x && y >= old_min.y && x < old_min.x + n && y < old_min.y + n) continue;
      occupied_[window_.slot(c)] = 0;
      entered->push_back(c);
    }
  }
  for (std::size_t k = first_entered; k < entered->size(); ++k) {
    const CellIndex& c = (*entered)[k];
    field_.recount(window_.slot(c), c, [this](const CellIndex& m) { return occupied(m); });
  }
  for (const CellIndex& c : leaving_flips) {
    if (window_.contains(c)) changed->push_back(c);
  }
}

void LocalObstacleMap::integrate(const LaserScan& scan, const Pose2& T_world_robot,
                                 std::vector<CellIndex>* changed) {
  for_each_scan_ray(scan, T_world_robot, [&](const ScanRay& ray) {
    const CellIndex hit_cell = window_.cell_of(ray.origin_world_m + ray.length_m * ray.direction_world);
    // Clear the cells the beam crossed, stopping a cell short of the return so a wall
    // seen at a grazing angle is not erased by its own beams.
    const double clear_until = ray.ends_on_return ? ray.length_m - 1.5 * window_.resolution_m() : ray.length_m;
    if (clear_until > 0.0) {
      // The rolling window's cells are anchored at the world origin.
      traverse_cells(Eigen::Vector2d::Zero(), window_.resolution_m(), ray.origin_world_m, ray.direction_world,
                     clear_until, [&](const CellIndex& c, double) {
                       if (!window_.contains(c)) return false;
                       // Most cells a beam crosses are free already: test before the call.
                       if (c != hit_cell && occupied_[window_.slot(c)] != 0) set_occupied(c, false, changed);
                       return true;
                     });
    }
    if (ray.ends_on_return) set_occupied(hit_cell, true, changed);
  });
}

}  // namespace formation
