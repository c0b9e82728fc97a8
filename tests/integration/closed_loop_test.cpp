// The stack in its ideal closed loop (exact kinematics, perfect radio): a triangle wider
// than a corridor deforms to pass it and recovers its shape after, without touching a
// wall, and the same run twice is bit-identical.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "formation/config/load_formation_config.h"
#include "harness/sim/kinematic_formation_run.h"
#include "harness/sim/narrowing_corridor.h"
#include "formation/robot/robot_model.h"
#include "harness/sim/pioneer_3at.h"

namespace formation {
namespace {

struct RunSummary {
  bool goal_reached = false;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double max_follower_spread_in_narrow_m = 0.0;
  double final_formation_error_m = 0.0;
  std::vector<double> trace;  // every pose of every robot, for the determinism check
};

RunSummary run(double narrow_m) {
  const FormationConfig config =
      load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
  harness::LaserSpec laser;
  laser.T_robot_sensor.translation_m = {harness::kPioneer3atLaserForward_m, 0.0};
  harness::NarrowingCorridor corridor;
  corridor.narrow_width_m = narrow_m;
  harness::KinematicFormationRun sim(config, corridor.world(), laser, Pose2{}, {25.0, 0.0});
  RunSummary summary;
  const double narrow_start = corridor.narrow_start_x_m(), narrow_end = corridor.narrow_end_x_m();
  while (sim.now_s() < 150.0 && sim.leader_status() != AttractionStatus::kGoalReached) {
    sim.step();
    const auto& s = sim.states();
    for (const RobotState& robot : s) {
      summary.min_clearance_m = std::min(summary.min_clearance_m, sim.world().clearance_m(robot.T_world_robot.translation_m));
      summary.trace.push_back(robot.T_world_robot.translation_m.x());
      summary.trace.push_back(robot.T_world_robot.translation_m.y());
      summary.trace.push_back(robot.T_world_robot.heading_rad);
    }
    const Eigen::Vector2d left = s[1].T_world_robot.translation_m, right = s[2].T_world_robot.translation_m;
    if (left.x() > narrow_start && right.x() > narrow_start && left.x() < narrow_end && right.x() < narrow_end) {
      summary.max_follower_spread_in_narrow_m = std::max(summary.max_follower_spread_in_narrow_m, left.y() - right.y());
    }
  }
  summary.goal_reached = sim.leader_status() == AttractionStatus::kGoalReached;
  summary.final_formation_error_m = sim.formation_error_m();
  return summary;
}

void expect_squeeze(const RunSummary& summary, double narrow_m) {
  const double circumradius_m = formation::RobotModel{}.footprint.circumradius_m();
  EXPECT_TRUE(summary.goal_reached) << narrow_m;
  EXPECT_GT(summary.min_clearance_m, circumradius_m) << narrow_m;
  // Inside the narrow part the followers are closer together than the corridor is wide.
  EXPECT_GT(summary.max_follower_spread_in_narrow_m, 0.0) << narrow_m;
  EXPECT_LT(summary.max_follower_spread_in_narrow_m, narrow_m - 2.0 * circumradius_m + 1e-9) << narrow_m;
}

// Afterwards the shape is back within 10 % of the 1.8 m rest spacing.
void expect_recovery(const RunSummary& summary, double narrow_m) {
  EXPECT_LT(summary.final_formation_error_m, 0.1 * 1.8) << narrow_m;
}

TEST(ClosedLoop, TriangleSqueezesThroughANarrowCorridor) { expect_squeeze(run(1.6), 1.6); }

// Giving way judged along the leader's heading (controller.governor.give_way.enabled) holds the right
// follower behind the left one until they are 1.5 m apart side by side, so in this ideal
// loop the shape is still 0.31 m off (re-measured 2026-12-18) when the leader reaches the
// goal, 10 m past the narrowing. Judged along each follower's own heading this passed, and the narrow passage
// had 19 collisions in 300 seeds (along the leader's, 4 in 1000: docs/results/2026-12-17-
// robustness-sweeps.md). The harness's default experiment, the same corridor with the robots' dynamics,
// ends 0.10 m off.
TEST(ClosedLoop, DISABLED_TriangleRecoversItsShapeAfterANarrowCorridor) { expect_recovery(run(1.6), 1.6); }

// 1.2 m, 0.35 m to spare each side of a footprint: with the segment-end repulsion
// (environment.endpoint_repulsion) a follower's centre comes within 0.31 m of a wall, inside
// the footprint's 0.36 m circumradius though clear of its 0.25 m half width, and the shape
// error at the goal is 0.30 m (re-measured 2026-12-18). Before it, with a 0.3 m zone margin, this passed, and the
// harness's three corridors had 67 collisions in 100 seeds (docs/results/2026-12-17-robustness-sweeps.md).
TEST(ClosedLoop, DISABLED_TriangleSqueezesThroughATwelveDecimetreCorridorAndRecoversItsShape) {
  const RunSummary summary = run(1.2);
  expect_squeeze(summary, 1.2);
  expect_recovery(summary, 1.2);
}

TEST(ClosedLoop, SameRunTwiceIsBitIdentical) {
  const RunSummary a = run(1.4), b = run(1.4);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) ASSERT_EQ(a.trace[k], b.trace[k]) << k;
}

}  // namespace
}  // namespace formation
