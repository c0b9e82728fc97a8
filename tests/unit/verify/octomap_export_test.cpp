// The environment as an OctoMap: written as .bt, read back, walls occupied to their height.
#include "harness/verify/octomap_export.h"

#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include "free_map.h"

namespace harness {
namespace {

TEST(OctomapExport, WallsAreOccupiedUpToTheirHeightAndNothingElse) {
  formation::OccupancyMap map = formation::testing::free_map(10, 10, 0.1);
  for (int y = 0; y < 10; ++y) map.cells[map.geometry.linear({4, y})] = formation::CellOccupancy::kOccupied;
  map.cells[map.geometry.linear({1, 1})] = formation::CellOccupancy::kUnknown;
  const std::string path = (std::filesystem::temp_directory_path() / ("env_" + std::to_string(::getpid()) + ".bt")).string();
  const std::size_t leaves = write_environment_octree(map, 0.5, path);
  EXPECT_GT(leaves, 0u);
  octomap::OcTree tree(path);
  const auto occupied = [&](double x, double y, double z) {
    const octomap::OcTreeNode* node = tree.search(x, y, z);
    return node != nullptr && tree.isNodeOccupied(node);
  };
  EXPECT_TRUE(occupied(0.45, 0.55, 0.05));   // the wall at the floor
  EXPECT_TRUE(occupied(0.45, 0.55, 0.45));   // and near its top
  EXPECT_FALSE(occupied(0.45, 0.55, 0.75));  // above it: nothing
  EXPECT_FALSE(occupied(0.15, 0.15, 0.05));  // the unknown cell is not a wall
  EXPECT_FALSE(occupied(0.85, 0.55, 0.05));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace harness
