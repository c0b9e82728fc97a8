#pragma once

#include <cstdint>
#include <vector>

#include "formation/planning/grid_geometry.h"
#include "formation/planning/inflation.h"
#include "formation/planning/occupancy_grid.h"

namespace formation {

/// Obstacle cells on a fixed grid, grown into cell costs by an InflationProfile: the fixed
/// ones (a prior map's) given at construction and never removed, and the others kept
/// incrementally: adding or removing one touches only its disk, and the cells whose cost
/// changed are reported for the planner to repair.
class InflatedObstacles {
 public:
  /// On `fixed_obstacles`' grid, with its occupied cells as the fixed obstacles.
  InflatedObstacles(const OccupancyGrid& fixed_obstacles, const InflationProfile& profile);

  const GridGeometry& geometry() const { return geometry_; }
  bool blocked(const CellIndex& c) const { return field_.blocked(geometry_.linear(c)); }
  /// Cost per metre crossed of cell `c`: +inf when blocked, >= 1 otherwise.
  double cost(const CellIndex& c) const { return field_.cost(geometry_.linear(c)); }
  bool occupied(const CellIndex& c) const { return occupied_[geometry_.linear(c)] != kFree; }

  /// Marks `c` (inside the grid) occupied or free; appends to `changed` every cell whose
  /// cost changed. Setting a cell to the state it has, or a fixed one, changes nothing.
  void set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* changed);

 private:
  static constexpr std::uint8_t kFree = 0, kOccupied = 1, kFixed = 2;

  GridGeometry geometry_;
  InflationField field_;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace formation
