#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace formation {

/// Integer coordinates of a grid cell: column x, row y.
struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex& other) const { return x == other.x && y == other.y; }
  bool operator!=(const CellIndex& other) const { return !(*this == other); }
};

/// Where a square-cell grid lies in the world: cell (0, 0) has its lower-left corner at
/// origin_world_m; x grows with the world x axis, y with the world y axis.
struct GridGeometry {
  Eigen::Vector2d origin_world_m = Eigen::Vector2d::Zero();
  double resolution_m = 0.5;
  int width = 0;   ///< cells along x
  int height = 0;  ///< cells along y

  std::size_t cell_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool contains(const CellIndex& c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  /// Row-major storage index of a cell inside the grid.
  std::size_t linear(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.x);
  }
  CellIndex from_linear(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)), static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  /// The cell containing world point p (may lie outside the grid). A point not finite or
  /// beyond a billion cells maps to a cell far outside every grid, never to an int overflow.
  CellIndex cell_of(const Eigen::Vector2d& p_world_m) const {
    const auto index = [](double cells) {
      constexpr double kFar = 1e9;
      return std::isfinite(cells) && std::abs(cells) < kFar ? static_cast<int>(std::floor(cells))
                                                            : -static_cast<int>(kFar);
    };
    return {index((p_world_m.x() - origin_world_m.x()) / resolution_m),
            index((p_world_m.y() - origin_world_m.y()) / resolution_m)};
  }
  /// World position of a cell's centre [m].
  Eigen::Vector2d centre_of(const CellIndex& c) const {
    return origin_world_m + resolution_m * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
  }
  /// World position in continuous cell coordinates: (0.5, 0.5) is cell (0, 0)'s centre.
  Eigen::Vector2d to_cell_coordinates(const Eigen::Vector2d& p_world_m) const {
    return (p_world_m - origin_world_m) / resolution_m;
  }
  bool contains_point(const Eigen::Vector2d& p_world_m) const { return contains(cell_of(p_world_m)); }
};

}  // namespace formation
