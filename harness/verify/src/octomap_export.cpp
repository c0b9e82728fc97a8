#include "harness/verify/octomap_export.h"

#include <cmath>
#include <stdexcept>

#include <octomap/OcTree.h>

namespace harness {

std::size_t write_environment_octree(const formation::OccupancyMap& map, double wall_height_m, const std::string& path) {
  const double r = map.geometry.resolution_m;
  octomap::OcTree tree(r);
  const int layers = std::max(1, static_cast<int>(std::ceil(wall_height_m / r)));
  for (int y = 0; y < map.geometry.height; ++y) {
    for (int x = 0; x < map.geometry.width; ++x) {
      if (map.at({x, y}) != formation::CellOccupancy::kOccupied) continue;
      const Eigen::Vector2d c = map.geometry.centre_of({x, y});
      for (int z = 0; z < layers; ++z) {
        tree.updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                         static_cast<float>((z + 0.5) * r)),
                        true, true);
      }
    }
  }
  tree.updateInnerOccupancy();
  if (!tree.writeBinary(path)) throw std::runtime_error(path + ": cannot be written");
  std::size_t occupied = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) occupied += tree.isNodeOccupied(*it) ? 1 : 0;
  return occupied;
}

}  // namespace harness
