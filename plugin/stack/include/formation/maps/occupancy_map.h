#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formation/planning/grid_geometry.h"
#include "formation/planning/occupancy_grid.h"

namespace formation {

/// What a map says about a cell.
enum class CellOccupancy : std::uint8_t { kFree, kOccupied, kUnknown };

/// A 2D map read from a file: its cells, where it lies in the world, and where it came
/// from. Row 0 of the cells is the bottom of the map (world y grows upwards), while row 0
/// of an image is its top; the loaders flip.
struct OccupancyMap {
  /// The file the map was read from, for messages and reports.
  std::string source;
  /// The image the cells came from (absolute or as the map file named it, resolved).
  std::string image_path;
  GridGeometry geometry;
  /// Row-major, geometry.linear(cell) indexes it.
  std::vector<CellOccupancy> cells;

  CellOccupancy at(const CellIndex& c) const { return cells[geometry.linear(c)]; }
  bool occupied_at_point(const Eigen::Vector2d& p_world_m) const {
    const CellIndex c = geometry.cell_of(p_world_m);
    return geometry.contains(c) && at(c) == CellOccupancy::kOccupied;
  }
  /// The map as the planners use it: occupied cells are obstacles, unknown ones free.
  OccupancyGrid to_occupancy_grid() const;
};

}  // namespace formation
