// The run's verification step by step: a contact the continuous check finds within a
// step, with both ends of the step clear, counts as a collision and as zero clearance.
#include "formation/robot/robot_model.h"
#include "harness/run/motion_verifier.h"

#include <limits>

#include <gtest/gtest.h>

#include "free_map.h"

namespace harness {
namespace {

// A Pioneer 3-AT footprint (RobotModel) at T_world_box.
OrientedBox pioneer_at(const formation::Pose2& T_world_box) { return place(formation::RobotModel{}.footprint, T_world_box); }

// A 4 m x 4 m map of 0.05 m cells with one wall a cell thin: x in [2, 2.05), y in [1, 3).
formation::OccupancyMap map_with_a_thin_wall() {
  formation::OccupancyMap map = formation::testing::free_map(80, 80, 0.05);
  for (int y = 20; y < 60; ++y) map.cells[map.geometry.linear({40, y})] = formation::CellOccupancy::kOccupied;
  return map;
}

RunResult fresh_result() {
  RunResult result;
  result.robots.resize(1);
  result.robots[0].min_clearance_m = std::numeric_limits<double>::infinity();
  result.min_clearance_m = std::numeric_limits<double>::infinity();
  result.min_inter_robot_distance_m = std::numeric_limits<double>::infinity();
  return result;
}

TEST(MotionVerifier, ATouchWithinAStepIsACollisionAndZeroClearance) {
  const OrientedBox start = pioneer_at(formation::Pose2{{1.5, 2.0}, 0.0});
  MotionVerifier verifier(map_with_a_thin_wall(), {start}, {"leader"});
  RunResult result = fresh_result();
  // A step that ends 0.2 m short of the wall: clear, and the clearance closed form.
  const OrientedBox short_of_it = pioneer_at(formation::Pose2{{1.545, 2.0}, 0.0});
  verifier.check_step({start}, {short_of_it}, 0.01, {}, true, &result);
  EXPECT_TRUE(result.collision_free);
  EXPECT_NEAR(result.min_clearance_m, 2.0 - 1.545 - 0.255, 1e-9);
  // Through the wall in one step, clear of it at the end (0.2 m beyond).
  const OrientedBox beyond = pioneer_at(formation::Pose2{{2.505, 2.0}, 0.0});
  verifier.check_step({short_of_it}, {beyond}, 0.02, {}, true, &result);
  EXPECT_FALSE(result.collision_free);
  EXPECT_NE(result.collision_description.find("leader"), std::string::npos) << result.collision_description;
  EXPECT_EQ(result.min_clearance_m, 0.0);
  EXPECT_EQ(result.robots[0].min_clearance_m, 0.0);
  EXPECT_EQ(result.min_clearance_time_s, 0.02);
}

}  // namespace
}  // namespace harness
