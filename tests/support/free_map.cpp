#include "free_map.h"

namespace formation::testing {

OccupancyMap free_map(int width, int height, double resolution_m, const Eigen::Vector2d& origin_world_m) {
  OccupancyMap map;
  map.geometry.origin_world_m = origin_world_m;
  map.geometry.resolution_m = resolution_m;
  map.geometry.width = width;
  map.geometry.height = height;
  map.cells.assign(map.geometry.cell_count(), CellOccupancy::kFree);
  return map;
}

}  // namespace formation::testing
