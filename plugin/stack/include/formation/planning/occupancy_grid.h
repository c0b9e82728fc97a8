#pragma once

#include <cstdint>
#include <vector>

#include "formation/planning/grid_geometry.h"

namespace formation {

/// A 2D occupancy map: each cell is free or occupied. Unknown space is free for planning
/// (the optimistic assumption that lets the planner explore partly unknown maps).
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  explicit OccupancyGrid(const GridGeometry& geometry)
      : geometry_(geometry), occupied_(geometry.cell_count(), 0) {}

  const GridGeometry& geometry() const { return geometry_; }
  bool occupied(const CellIndex& c) const { return occupied_[geometry_.linear(c)] != 0; }
  void set_occupied(const CellIndex& c, bool occupied) { occupied_[geometry_.linear(c)] = occupied ? 1 : 0; }

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace formation
