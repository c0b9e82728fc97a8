#pragma once

#include <cstdint>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/planning/rolling_window.h"

namespace formation {

/// The obstacles around the robot at local-planner resolution, from its laser scans, on a
/// window that moves with it. A scan marks the cells of its returns occupied and the cells
/// its beams cross free; occupied cells are grown by the robot's radius into blocked cells
/// by counting, as InflatedObstacles does, so every change is local and reported.
class LocalObstacleMap {
 public:
  LocalObstacleMap(int size_cells, double resolution_m, double inflation_radius_m);

  const RollingWindow& window() const { return window_; }
  bool blocked(const CellIndex& world_cell) const {
    return !window_.contains(world_cell) || counts_[window_.slot(world_cell)] > 0;
  }
  bool occupied(const CellIndex& world_cell) const {
    return window_.contains(world_cell) && occupied_[window_.slot(world_cell)] != 0;
  }

  /// Moves the window so that its min cell is `min_cell`. Cells that leave are forgotten;
  /// cells that enter are free. `flipped` receives the cells inside the new window whose
  /// blocked state changed, `entered` the cells that entered.
  void move_to(const CellIndex& min_cell, std::vector<CellIndex>* flipped, std::vector<CellIndex>* entered);

  /// Integrates one scan taken at T_world_robot; `flipped` receives the cells whose
  /// blocked state changed.
  void integrate(const LaserScan& scan, const Pose2& T_world_robot, std::vector<CellIndex>* flipped);

  /// Marks one world cell (inside the window) occupied or free.
  void set_occupied(const CellIndex& world_cell, bool occupied, std::vector<CellIndex>* flipped);

 private:
  RollingWindow window_;
  std::vector<CellIndex> disk_;
  std::vector<std::uint16_t> counts_;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace formation
