// The simulated world: exact grid ray casting, people on scripted paths, robot boxes.
#include <cmath>

#include <gtest/gtest.h>

#include "harness/sim/grid_world.h"
#include "harness/sim/oriented_box.h"
#include "harness/sim/walking_person.h"

namespace harness {
namespace {

// A 20 x 20 map of 0.1 m cells at the origin, with a wall in column 15 (x in [1.5, 1.6)).
formation::OccupancyMap room() {
  formation::OccupancyMap map;
  map.geometry.resolution_m = 0.1;
  map.geometry.width = map.geometry.height = 20;
  map.cells.assign(400, formation::CellOccupancy::kFree);
  for (int y = 0; y < 20; ++y) map.cells[map.geometry.linear({15, y})] = formation::CellOccupancy::kOccupied;
  map.cells[map.geometry.linear({3, 3})] = formation::CellOccupancy::kUnknown;  // unknown is free
  return map;
}

TEST(GridWorld, RaysHitTheFirstOccupiedCellsBoundaryExactly) {
  const GridWorld world(room());
  EXPECT_NEAR(world.ray_distance_m({0.25, 1.0}, {1.0, 0.0}, 8.0), 1.25, 1e-12);
  const double a = M_PI / 3.0;
  // leaves through the top (y = 2) at x = 1.375, before reaching the wall at x = 1.5
  EXPECT_TRUE(std::isinf(world.ray_distance_m({0.25, 0.05}, {std::cos(a), std::sin(a)}, 8.0)));
  const double b = M_PI / 6.0;
  EXPECT_NEAR(world.ray_distance_m({0.25, 0.05}, {std::cos(b), std::sin(b)}, 8.0), 1.25 / std::cos(b), 1e-12);
  // Away from the wall: nothing until the map ends.
  EXPECT_TRUE(std::isinf(world.ray_distance_m({1.0, 1.0}, {-1.0, 0.0}, 8.0)));
  // Beyond the maximum range: nothing.
  EXPECT_TRUE(std::isinf(world.ray_distance_m({0.25, 1.0}, {1.0, 0.0}, 1.2)));
  // From inside a wall: 0.
  EXPECT_EQ(world.ray_distance_m({1.55, 1.0}, {1.0, 0.0}, 8.0), 0.0);
  // From outside the map, the ray enters it and still finds the wall.
  EXPECT_NEAR(world.ray_distance_m({-1.0, 1.0}, {1.0, 0.0}, 8.0), 2.5, 1e-12);
  EXPECT_FALSE(world.occupied_at({0.35, 0.35}));  // the unknown cell
}

TEST(WalkingPerson, WalksItsPathAtItsSpeedThenStands) {
  WalkingPerson p;
  p.waypoints_world_m = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}};
  p.speed_mps = 0.5;
  p.start_time_s = 1.0;
  EXPECT_EQ(p.position_at(0.5), Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR((p.position_at(3.0) - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.position_at(6.0) - Eigen::Vector2d(2.0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.position_at(100.0) - Eigen::Vector2d(2.0, 1.0)).norm(), 0.0, 1e-12);
  p.back_and_forth = true;
  // The path is 3 m long: after 4 m the person is 1 m back from its end, at the corner.
  EXPECT_NEAR((p.position_at(1.0 + 8.0) - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(RayShapes, CircleAndRotatedBoxDistances) {
  EXPECT_NEAR(ray_circle_distance_m({0, 0}, {1, 0}, {3, 0}, 0.5), 2.5, 1e-12);
  EXPECT_NEAR(ray_circle_distance_m({0, 0}, {1, 0}, {3, 0.3}, 0.5), 3.0 - 0.4, 1e-12);
  EXPECT_TRUE(std::isinf(ray_circle_distance_m({0, 0}, {1, 0}, {3, 0.6}, 0.5)));
  EXPECT_TRUE(std::isinf(ray_circle_distance_m({0, 0}, {-1, 0}, {3, 0}, 0.5)));
  EXPECT_EQ(ray_circle_distance_m({3, 0.1}, {1, 0}, {3, 0}, 0.5), 0.0);
  // A 1 m x 0.5 m box at (3, 0) turned 90 degrees: its near face is at x = 3 - 0.25.
  const OrientedBox box{formation::Pose2{{3.0, 0.0}, M_PI / 2.0}, 1.0, 0.5};
  EXPECT_NEAR(box.ray_distance_m({0, 0}, {1, 0}), 2.75, 1e-12);
  EXPECT_NEAR(box.ray_distance_m({3.0, -3.0}, {0, 1}), 2.5, 1e-12);  // long side along y
  EXPECT_TRUE(std::isinf(box.ray_distance_m({0, 0.6}, {1, 0})));
  EXPECT_EQ(box.ray_distance_m({3.0, 0.1}, {1, 0}), 0.0);
}

}  // namespace
}  // namespace harness
