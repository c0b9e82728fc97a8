// The leader's planner-reactor in the stack's ideal closed loop: a corridor whose cross
// wall has one door off the straight line to the goal.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "formation/config/load_formation_config.h"
#include "formation/planning/planner_reactor.h"
#include "harness/sim/corridor_with_door.h"
#include "harness/sim/kinematic_formation_run.h"
#include "formation/robot/robot_model.h"
#include "harness/sim/pioneer_3at.h"
#include "two_robot_column.h"

namespace formation {
namespace {

struct Outcome {
  AttractionStatus status = AttractionStatus::kNoGoal;
  double time_s = 0.0;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double final_formation_error_m = 0.0;
};

// `prior_map`: the leader knows the walls; otherwise it learns them from its scans.
Outcome drive_through_the_door(const FormationConfig& config, bool prior_map) {
  const harness::CorridorWithDoor corridor;
  const harness::SegmentWorld world = corridor.world();
  const OccupancyGrid map = prior_map ? world.rasterise(corridor.grid(0.5)) : OccupancyGrid(corridor.grid(0.5));
  harness::LaserSpec laser;
  laser.T_robot_sensor.translation_m = {harness::kPioneer3atLaserForward_m, 0.0};
  harness::KinematicFormationRun run(config, world, laser, Pose2{}, {20.0, 0.0},
                                     std::make_unique<PlannerReactor>(map, config.planner, config.robot.footprint));
  Outcome outcome;
  while (run.now_s() < 150.0) {
    run.step();
    for (const RobotState& s : run.states()) {
      outcome.min_clearance_m = std::min(outcome.min_clearance_m, world.clearance_m(s.T_world_robot.translation_m));
    }
    outcome.status = run.leader_status();
    if (outcome.status == AttractionStatus::kGoalReached || requires_stop(outcome.status)) break;
  }
  outcome.time_s = run.now_s();
  outcome.final_formation_error_m = run.formation_error_m();
  return outcome;
}

TEST(LeaderNavigation, LeaderWithAFollowerFindsTheDoorOnAKnownMap) {
  const Outcome o = drive_through_the_door(testing::two_robot_column(), true);
  EXPECT_EQ(o.status, AttractionStatus::kGoalReached) << to_string(o.status) << " at " << o.time_s << " s";
  EXPECT_GT(o.min_clearance_m, formation::RobotModel{}.footprint.circumradius_m());
}

TEST(LeaderNavigation, LeaderWithAFollowerFindsTheDoorOnAnUnknownMap) {
  const Outcome o = drive_through_the_door(testing::two_robot_column(), false);
  EXPECT_EQ(o.status, AttractionStatus::kGoalReached) << to_string(o.status) << " at " << o.time_s << " s";
  EXPECT_GT(o.min_clearance_m, formation::RobotModel{}.footprint.circumradius_m());
}

TEST(LeaderNavigation, TriangleFollowsItsLeaderThroughTheDoorOnAKnownMap) {
  const FormationConfig config =
      load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
  const Outcome o = drive_through_the_door(config, true);
  EXPECT_EQ(o.status, AttractionStatus::kGoalReached) << to_string(o.status) << " at " << o.time_s << " s";
  EXPECT_GT(o.min_clearance_m, formation::RobotModel{}.footprint.circumradius_m());
  EXPECT_LT(o.final_formation_error_m, 0.18);  // 10 % of the 1.8 m rest width
}

}  // namespace
}  // namespace formation
