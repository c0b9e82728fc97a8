#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/maps/occupancy_map.h"
#include "formation/planning/block_counts.h"

namespace harness {

/// The static part of a simulated world: the occupied cells of a map, as walls a laser sees
/// and robots hit. Unknown cells are free. Outside the map there is nothing.
class GridWorld {
 public:
  explicit GridWorld(const formation::OccupancyMap& map);

  const formation::GridGeometry& geometry() const { return geometry_; }
  bool occupied(const formation::CellIndex& c) const {
    return geometry_.contains(c) && occupied_[geometry_.linear(c)] != 0;
  }
  bool occupied_at(const Eigen::Vector2d& p_world_m) const { return occupied(geometry_.cell_of(p_world_m)); }

  /// Distance from `origin_world_m` along the unit `direction_world` to the first occupied
  /// cell's boundary, exactly, or +inf when none lies within `max_range_m` [m]. A ray
  /// starting inside an occupied cell hits at 0.
  ///
  /// The ray walks blocks of cells (Amanatides and Woo's traversal; BlockCounts), and
  /// walks cell by cell only through the blocks that hold an occupied cell; the result is
  /// that of walking every cell (a test checks).
  double ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world,
                        double max_range_m) const;

 private:
  formation::GridGeometry geometry_;
  std::vector<std::uint8_t> occupied_;
  formation::BlockCounts occupied_in_block_;
};

}  // namespace harness
