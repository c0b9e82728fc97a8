#pragma once

#include <cstdint>
#include <vector>

#include "formation/planning/grid_geometry.h"

namespace formation {

/// Obstacle cells grown by a radius, kept incrementally: each cell counts the occupied
/// cells whose centre lies within the radius of its own, so adding or removing one
/// obstacle cell touches only its disk, and the cells whose blocked state flipped are
/// reported for the planner to repair.
class InflatedObstacles {
 public:
  /// `radius_m` >= 0: a cell is blocked when an occupied cell's centre is within it.
  InflatedObstacles(const GridGeometry& geometry, double radius_m);

  const GridGeometry& geometry() const { return geometry_; }
  bool blocked(const CellIndex& c) const { return counts_[geometry_.linear(c)] > 0; }
  bool occupied(const CellIndex& c) const { return occupied_[geometry_.linear(c)] != 0; }

  /// Marks `c` (inside the grid) occupied or free; appends to `flipped` every cell whose
  /// blocked state changed. Setting a cell to the state it has changes nothing.
  void set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* flipped);

 private:
  GridGeometry geometry_;
  std::vector<CellIndex> disk_;  // offsets within the radius
  std::vector<std::uint16_t> counts_;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace formation
