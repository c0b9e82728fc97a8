#include "formation/planning/local_obstacle_map.h"

#include <algorithm>
#include <limits>

#include "formation/planning/grid_traversal.h"
#include "formation/planning/scan_rays.h"

namespace formation {

LocalObstacleMap::LocalObstacleMap(int size_cells, double resolution_m, const InflationProfile& inflation)
    : window_(size_cells, resolution_m),
      field_(inflation, resolution_m, window_.slot_count()),
      occupied_(window_.slot_count(), 0),
      block_shift_(size_cells % 8 == 0 ? 3 : size_cells % 4 == 0 ? 2 : size_cells % 2 == 0 ? 1 : 0),
      block_window_(size_cells >> block_shift_, resolution_m * (1 << block_shift_)),
      occupied_in_block_(block_window_.slot_count(), 0) {}

void LocalObstacleMap::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* changed) {
  if (!window_.contains(c)) return;
  std::uint8_t& state = occupied_[window_.slot(c)];
  if ((state != 0) == occupied) return;
  state = occupied ? 1 : 0;
  std::uint16_t& in_block = occupied_in_block_[block_window_.slot(block_of(c))];
  in_block = occupied ? in_block + 1 : in_block - 1;
  field_.spread(
      c, occupied,
      [this](const CellIndex& n) { return window_.contains(n) ? window_.slot(n) : InflationField::kNoSlot; },
      changed);
}

namespace {

// Visits, row by row, the cells of the n x n square at `min` that lie outside the one at
// `other_min`.
template <typename Visit>
void for_each_cell_outside(const CellIndex& min, const CellIndex& other_min, int n, const Visit& visit) {
  for (int y = min.y; y < min.y + n; ++y) {
    const bool row_shared = y >= other_min.y && y < other_min.y + n;
    const int skip_from = row_shared ? std::max(min.x, other_min.x) : min.x + n;
    const int skip_to = row_shared ? std::min(min.x + n, other_min.x + n) : min.x + n;
    for (int x = min.x; x < skip_from; ++x) visit(CellIndex{x, y});
    for (int x = std::max(skip_from, skip_to); x < min.x + n; ++x) visit(CellIndex{x, y});
  }
}

}  // namespace

void LocalObstacleMap::move_to(const CellIndex& min_cell, std::vector<CellIndex>* changed,
                               std::vector<CellIndex>* entered) {
  const CellIndex old_min = window_.min_cell();
  if (old_min == min_cell) return;
  const int n = window_.size();
  const RollingWindow old_window = window_;
  RollingWindow next = window_;
  next.set_min_cell(min_cell);
  // Forget the occupied cells that leave, while they are still inside the old window, so
  // the counts of the cells that stay lose their contribution.
  std::vector<CellIndex> leaving_flips;
  for_each_cell_outside(old_min, min_cell, n, [&](const CellIndex& c) {
    if (occupied(c)) set_occupied(c, false, &leaving_flips);
  });
  // The slots of the cells that left now hold the cells that enter: they are free, and
  // grown into by the obstacles that stayed, whose disks are spread over them alone.
  window_ = next;
  block_window_.set_min_cell(block_of(min_cell));
  for_each_cell_outside(min_cell, old_min, n, [&](const CellIndex& c) {
    const std::size_t slot = window_.slot(c);
    occupied_[slot] = 0;
    field_.clear(slot);
    entered->push_back(c);
  });
  const auto entered_slot = [&](const CellIndex& m) {
    return window_.contains(m) && !old_window.contains(m) ? window_.slot(m) : InflationField::kNoSlot;
  };
  const int reach = field_.reach_cells();
  const CellIndex stay_min{std::max(old_min.x, min_cell.x), std::max(old_min.y, min_cell.y)};
  const CellIndex stay_end{std::min(old_min.x, min_cell.x) + n, std::min(old_min.y, min_cell.y) + n};
  const auto spread_row = [&](int y, int x_from, int x_to) {
    for (int x = x_from; x < x_to; ++x) {
      if (occupied_[window_.slot({x, y})] != 0) field_.add({x, y}, entered_slot);
    }
  };
  for (int y = stay_min.y; y < stay_end.y; ++y) {
    // Only obstacles within the disk's reach of the staying cells' edge reach the entered ones.
    if (y - reach < stay_min.y || y + reach >= stay_end.y) {
      spread_row(y, stay_min.x, stay_end.x);
    } else {
      const int left_end = std::min(stay_end.x, stay_min.x + reach);
      spread_row(y, stay_min.x, left_end);
      spread_row(y, std::max(left_end, stay_end.x - reach), stay_end.x);
    }
  }
  for (const CellIndex& c : leaving_flips) {
    if (window_.contains(c)) changed->push_back(c);
  }
}

void LocalObstacleMap::integrate(const LaserScan& scan, const Pose2& T_world_robot,
                                 std::vector<CellIndex>* changed) {
  for_each_scan_ray(scan, T_world_robot, [&](const ScanRay& ray) { integrate(ray, changed); });
}

void LocalObstacleMap::integrate(const ScanRay& ray, std::vector<CellIndex>* changed) {
  const CellIndex hit_cell = window_.cell_of(ray.origin_world_m + ray.length_m * ray.direction_world);
  // Clear the cells the beam crossed, stopping a cell short of the return so a wall
  // seen at a grazing angle is not erased by its own beams.
  const double clear_until = ray.ends_on_return ? ray.length_m - 1.5 * window_.resolution_m() : ray.length_m;
  // A beam from outside the window clears nothing in it; one from inside stops where it
  // leaves, and once out it stays out.
  if (clear_until > 0.0 && window_.contains(window_.cell_of(ray.origin_world_m))) {
    const CellIndex first_block = block_window_.min_cell();
    const CellIndex last_block = block_of({window_.min_cell().x + window_.size() - 1,
                                           window_.min_cell().y + window_.size() - 1});
    // Most cells a beam crosses are free already, and most blocks hold no occupied cell.
    // The rolling window's cells are anchored at the world origin.
    traverse_marked_blocks(
        Eigen::Vector2d::Zero(), window_.resolution_m(), 1 << block_shift_, ray.origin_world_m,
        ray.direction_world, clear_until,
        [&](const CellIndex& block) {
          if (block.x < first_block.x || block.y < first_block.y || block.x > last_block.x ||
              block.y > last_block.y) {
            return BlockWalk::kStop;
          }
          return occupied_in_block_[block_window_.slot(block)] != 0 ? BlockWalk::kCells : BlockWalk::kSkip;
        },
        [&](const CellIndex& c, double) {
          if (!window_.contains(c)) return false;
          if (c != hit_cell && occupied_[window_.slot(c)] != 0) set_occupied(c, false, changed);
          return true;
        });
  }
  if (ray.ends_on_return) set_occupied(hit_cell, true, changed);
}

}  // namespace formation
