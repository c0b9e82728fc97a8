// The simulated world: exact grid ray casting, people on scripted paths, robot boxes.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "formation/planning/grid_traversal.h"
#include "free_map.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/oriented_box.h"
#include "harness/sim/walking_person.h"

namespace harness {
namespace {

// A 20 x 20 map of 0.1 m cells at the origin, with a wall in column 15 (x in [1.5, 1.6)).
formation::OccupancyMap room() {
  formation::OccupancyMap map = formation::testing::free_map(20, 20, 0.1);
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

// A 90 x 70 map of 0.05 m cells with random blocks, some cells unknown.
formation::OccupancyMap random_blocks(unsigned seed) {
  formation::OccupancyMap map = formation::testing::free_map(90, 70, 0.05, {-1.0, 0.5});
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> x(0, 89), y(0, 69), size(1, 12);
  for (int block = 0; block < 14; ++block) {
    const int x0 = x(random), y0 = y(random), sx = size(random), sy = size(random);
    for (int j = y0; j < std::min(70, y0 + sy); ++j) {
      for (int i = x0; i < std::min(90, x0 + sx); ++i) map.cells[map.geometry.linear({i, j})] = formation::CellOccupancy::kOccupied;
    }
  }
  for (int k = 0; k < 50; ++k) map.cells[map.geometry.linear({x(random), y(random)})] = formation::CellOccupancy::kUnknown;
  return map;
}

// Every cell walked from an origin inside the map: what the block-skipping ray caster must
// read.
double walked_ray_distance_m(const formation::OccupancyMap& map, const Eigen::Vector2d& origin,
                             const Eigen::Vector2d& direction, double max_range_m) {
  const formation::GridGeometry& g = map.geometry;
  double hit = std::numeric_limits<double>::infinity();
  formation::traverse_cells(g.origin_world_m, g.resolution_m, origin, direction, max_range_m,
                            [&](const formation::CellIndex& c, double t_m) {
                              if (!g.contains(c)) return false;
                              if (map.cells[g.linear(c)] != formation::CellOccupancy::kOccupied) return true;
                              hit = t_m;
                              return false;
                            });
  return hit <= max_range_m ? hit : std::numeric_limits<double>::infinity();
}

TEST(GridWorld, BlockSkippingRaysHitWhereWalkingEveryCellHits) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const formation::OccupancyMap map = random_blocks(seed);
    const GridWorld world(map);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> x(-0.99, 3.49), y(0.51, 3.99), angle(-M_PI, M_PI), range(0.5, 8.0);
    int hits = 0;
    for (int ray = 0; ray < 1000; ++ray) {
      const Eigen::Vector2d origin(x(random), y(random));
      // Every eighth ray runs along a grid line or a diagonal, where rounding bites.
      const double a = ray % 8 == 0 ? (ray / 8 % 8) * M_PI / 4.0 : angle(random), max_range = range(random);
      const Eigen::Vector2d direction(std::cos(a), std::sin(a));
      const double expected = walked_ray_distance_m(map, origin, direction, max_range);
      const double got = world.ray_distance_m(origin, direction, max_range);
      if (std::isinf(expected)) {
        EXPECT_TRUE(std::isinf(got)) << "seed " << seed << " ray " << ray << ": " << got;
      } else {
        ++hits;
        EXPECT_NEAR(got, expected, 1e-9) << "seed " << seed << " ray " << ray;
      }
    }
    EXPECT_GT(hits, 300);
  }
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
