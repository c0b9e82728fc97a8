// Verification geometry: merged wall boxes, clearances against closed forms, and
// continuous checks that catch a robot tunnelling through a thin wall.
#include "formation/robot/robot_model.h"
#include "harness/verify/collision_world.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "free_map.h"

namespace harness {
namespace {

// A Pioneer 3-AT footprint (RobotModel) at T_world_box.
OrientedBox pioneer_at(const formation::Pose2& T_world_box) { return place(formation::RobotModel{}.footprint, T_world_box); }

// A 10 m x 4 m map of 0.05 m cells: an L of walls, and a 1-cell-thin wall at x = 5.
formation::OccupancyMap map_with_walls() {
  formation::OccupancyMap map = formation::testing::free_map(200, 80, 0.05);
  const auto set = [&](int x, int y) { map.cells[map.geometry.linear({x, y})] = formation::CellOccupancy::kOccupied; };
  for (int x = 0; x < 200; ++x) set(x, 0);   // floor wall, y in [0, 0.05)
  for (int y = 0; y < 80; ++y) set(0, y);    // left wall
  for (int y = 20; y < 60; ++y) set(100, y);  // thin wall x in [5, 5.05), y in [1, 3)
  return map;
}

TEST(MergeOccupiedCells, CoversEveryOccupiedCellOnceWithFewBoxes) {
  const formation::OccupancyMap map = map_with_walls();
  const std::vector<WallBox> boxes = merge_occupied_cells(map);
  EXPECT_LE(boxes.size(), 4u);  // floor row, left column above it, thin wall
  std::vector<int> covered(map.geometry.cell_count(), 0);
  for (const WallBox& b : boxes) {
    const formation::CellIndex lo = map.geometry.cell_of(b.min_world_m + Eigen::Vector2d::Constant(1e-6));
    const formation::CellIndex hi = map.geometry.cell_of(b.max_world_m - Eigen::Vector2d::Constant(1e-6));
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) ++covered[map.geometry.linear({x, y})];
    }
  }
  for (std::size_t i = 0; i < covered.size(); ++i) {
    EXPECT_EQ(covered[i], map.cells[i] == formation::CellOccupancy::kOccupied ? 1 : 0) << i;
  }
}

TEST(CollisionWorld, ClearanceToTheNearestWall) {
  const CollisionWorld world(map_with_walls(), 1.0);
  // A 0.51 x 0.50 footprint at (3, 1.0): its lower face at y = 0.75, the floor wall's top
  // at y = 0.05.
  EXPECT_NEAR(world.clearance_m(pioneer_at(formation::Pose2{{3.0, 1.0}, 0.0})), 0.70, 1e-9);
  // Turned 90 degrees, the 0.51 m length is along y.
  EXPECT_NEAR(world.clearance_m(pioneer_at(formation::Pose2{{3.0, 1.0}, M_PI / 2.0})), 1.0 - 0.255 - 0.05, 1e-9);
  // Beside the thin wall: 4.5 - 0.255 from x = 4.745 to 5.
  EXPECT_NEAR(world.clearance_m(pioneer_at(formation::Pose2{{4.5, 2.0}, 0.0})), 5.0 - 4.5 - 0.255, 1e-9);
  EXPECT_EQ(world.clearance_m(pioneer_at(formation::Pose2{{5.0, 2.0}, 0.0})), 0.0);  // overlapping
}

// Told a bound, the clearance is the one measured without: to the bit, whether the bound
// is loose, tight or too low (then it is measured again without one).
TEST(CollisionWorld, ClearanceBelowABoundIsTheClearance) {
  formation::OccupancyMap map = map_with_walls();
  std::mt19937 rng(9);
  std::bernoulli_distribution clutter(0.01);
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    if (clutter(rng)) map.cells[i] = formation::CellOccupancy::kOccupied;
  }
  const CollisionWorld world(map, 1.0);
  std::uniform_real_distribution<double> x(0.3, 9.7), y(0.3, 3.7), heading(-M_PI, M_PI), factor(0.0, 3.0);
  for (int k = 0; k < 300; ++k) {
    const OrientedBox footprint = pioneer_at(formation::Pose2{{x(rng), y(rng)}, heading(rng)});
    const double clearance = world.clearance_m(footprint);
    for (const double below : {clearance + 1e-3, clearance + 0.05, clearance * factor(rng) + 1e-6, 0.0}) {
      EXPECT_EQ(world.clearance_m(footprint, below), clearance) << "pose " << k << ", bound " << below;
    }
  }
}

TEST(CollisionWorld, ContinuousCheckCatchesTunnellingThroughAThinWall) {
  const CollisionWorld world(map_with_walls(), 1.0);
  const OrientedBox before = pioneer_at(formation::Pose2{{4.5, 2.0}, 0.0});
  const formation::Pose2 after{{5.6, 2.0}, 0.0};
  // Both end poses are clear of the wall ...
  EXPECT_GT(world.clearance_m(before), 0.2);
  EXPECT_GT(world.clearance_m({after}), 0.2);
  // ... but the motion between them crosses it.
  const SweepContact contact = world.sweep(before, after);
  EXPECT_TRUE(contact.collides);
  EXPECT_NEAR(contact.time_of_contact, (5.0 - 4.755) / 1.1, 0.01);
  // A motion along the wall, beside it, touches nothing.
  EXPECT_FALSE(world.sweep(before, formation::Pose2{{4.5, 2.5}, 0.2}).collides);
}

TEST(CollisionWorld, FootprintsDistanceAndSweepPastEachOther) {
  const OrientedBox a = pioneer_at(formation::Pose2{{0.0, 0.0}, 0.0}), b = pioneer_at(formation::Pose2{{1.0, 0.0}, 0.0});
  EXPECT_NEAR(CollisionWorld::distance_between(a, b), 1.0 - 0.51, 1e-9);
  EXPECT_EQ(CollisionWorld::distance_between(a, pioneer_at(formation::Pose2{{0.3, 0.0}, 0.0})), 0.0);
  // Swapping places head-on collides; passing side by side does not.
  EXPECT_TRUE(CollisionWorld::sweep_pair(a, b.T_world_box, b, a.T_world_box).collides);
  const OrientedBox c = pioneer_at(formation::Pose2{{1.0, 0.6}, 0.0});
  EXPECT_FALSE(CollisionWorld::sweep_pair(a, formation::Pose2{{1.0, 0.0}, 0.0}, c,
                                          formation::Pose2{{0.0, 0.6}, 0.0}).collides);
}

TEST(SweepReach, BoundsEveryPointsTravel) {
  const OrientedBox box = pioneer_at(formation::Pose2{{0.0, 0.0}, 0.0});
  EXPECT_NEAR(sweep_reach_m(box, formation::Pose2{{0.3, 0.4}, 0.0}), 0.5, 1e-12);
  EXPECT_NEAR(sweep_reach_m(box, formation::Pose2{{0.0, 0.0}, 0.2}), 0.2 * 0.5 * std::hypot(0.51, 0.50), 1e-12);
}

}  // namespace
}  // namespace harness
