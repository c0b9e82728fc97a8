#pragma once

#include <cstdint>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/planning/inflation.h"
#include "formation/planning/rolling_window.h"
#include "formation/planning/scan_rays.h"

namespace formation {

/// The obstacles around the robot at local-planner resolution, from its laser scans, on a
/// window that moves with it. A scan marks the cells of its returns occupied and the cells
/// its beams cross free; occupied cells are grown into cell costs by an InflationProfile
/// (an InflationField on the window's slots), so every change is local and reported.
class LocalObstacleMap {
 public:
  LocalObstacleMap(int size_cells, double resolution_m, const InflationProfile& inflation);

  const RollingWindow& window() const { return window_; }
  bool blocked(const CellIndex& world_cell) const {
    return !window_.contains(world_cell) || field_.blocked(window_.slot(world_cell));
  }
  /// Cost per metre crossed of a world cell inside the window: +inf when blocked, >= 1.
  double cost(const CellIndex& world_cell) const { return field_.cost(window_.slot(world_cell)); }
  /// The same in thousandths, rounded (InflationField::milli_cost).
  std::int64_t milli_cost(const CellIndex& world_cell) const { return field_.milli_cost(window_.slot(world_cell)); }
  /// blocked() and milli_cost() of the cell inside the window that window() stores at `slot`.
  bool slot_blocked(std::size_t slot) const { return field_.blocked(slot); }
  std::int64_t slot_milli_cost(std::size_t slot) const { return field_.milli_cost(slot); }
  bool occupied(const CellIndex& world_cell) const {
    return window_.contains(world_cell) && occupied_[window_.slot(world_cell)] != 0;
  }

  /// Moves the window so that its min cell is `min_cell`. Cells that leave are forgotten;
  /// cells that enter are free, and costed by the obstacles that stayed. `changed` receives the cells inside the new window whose
  /// cost changed, `entered` the cells that entered.
  void move_to(const CellIndex& min_cell, std::vector<CellIndex>* changed, std::vector<CellIndex>* entered);

  /// Integrates one scan taken at T_world_robot; `changed` receives the cells whose cost
  /// changed.
  void integrate(const LaserScan& scan, const Pose2& T_world_robot, std::vector<CellIndex>* changed);
  /// Integrates one beam of a scan (for_each_scan_ray), the same way.
  void integrate(const ScanRay& ray, std::vector<CellIndex>* changed);

  /// Marks one world cell (inside the window) occupied or free.
  void set_occupied(const CellIndex& world_cell, bool occupied, std::vector<CellIndex>* changed);

 private:
  // The world block (blocks of 2^block_shift_ cells a side) that holds a world cell.
  CellIndex block_of(const CellIndex& world_cell) const {
    return {world_cell.x >> block_shift_, world_cell.y >> block_shift_};
  }

  RollingWindow window_;
  InflationField field_;
  std::vector<std::uint8_t> occupied_;
  // Beams walk blocks of 8 x 8 cells (or the largest power of two below 8 that divides
  // the window), and cell by cell only through blocks with an occupied cell. The blocks'
  // counts roll as the cells do, on a window of blocks: the world block holding the
  // window's min cell at its min, so that each world block shares its slot with those of
  // its cells.
  int block_shift_ = 0;
  RollingWindow block_window_;
  std::vector<std::uint16_t> occupied_in_block_;  // by block_window_'s slots
};

}  // namespace formation
