// The control cycle's stages one by one (InputCheck, StructureStage, GiveWay, MemoryFrame,
// BrakingLimit through the one robot model) and RobotCycle, the per-robot cycle every caller runs.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "formation/config/load_formation_config.h"
#include "formation/control/braking_limit.h"
#include "formation/control/formation_controller.h"
#include "formation/control/give_way.h"
#include "formation/control/input_check.h"
#include "formation/control/memory_frame.h"
#include "formation/control/robot_cycle.h"
#include "formation/control/straight_line_attraction.h"
#include "formation/control/structure_stage.h"
#include "formation/planning/planner_reactor.h"
#include "harness/sim/segment_world.h"
#include "team_states.h"
#include "free_map.h"

namespace formation {
namespace {

using testing::input_for;
using testing::team_at_rest;

FormationConfig triangle() {
  return load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
}

LaserScan scan_of(const harness::SegmentWorld& world, const Pose2& T_world_robot, double stamp_s) {
  harness::LaserSpec laser;
  laser.T_robot_sensor = Pose2{{0.16, 0.0}, 0.0};
  return world.scan(T_world_robot, laser, stamp_s);
}

// Whether follower `self` gives way this cycle, by `give_way`, with `team` as its input
// at t = 0 s (the inputs checked first, as the controller does).
bool gives_way(GiveWay* give_way, const FormationConfig& config, RobotIndex self,
               const std::vector<std::optional<RobotState>>& team) {
  const LaserScan scan = scan_of(harness::SegmentWorld({}), team[self]->T_world_robot, 0.0);
  InputCheck inputs(config.formation, self, config.controller.inputs);
  ControlDiagnostics diag;
  EXPECT_EQ(inputs.check(input_for(self, team, &scan, 0.0), &diag), std::nullopt);
  return give_way->yields_to_teammate(input_for(self, team, &scan, 0.0), inputs);
}

TEST(InputCheck, FreshLinkedTeammatesBecomeTheStructuresEndpoints) {
  FormationConfig config = triangle();
  auto team = team_at_rest(config, Pose2{}, 5.0);
  team[2]->stamp_s = 5.0 - 2.0 * config.controller.inputs.teammate_timeout_s;  // right: stale
  const LaserScan scan = scan_of(harness::SegmentWorld({}), team[1]->T_world_robot, 5.0);

  ControlDiagnostics diag;
  InputCheck brake(config.formation, 1, config.controller.inputs);  // policy kBrake
  EXPECT_EQ(brake.check(input_for(1, team, &scan, 5.0), &diag), SafeStopReason::kTeammateStale);
  EXPECT_EQ(diag.stale_teammates, std::vector<RobotIndex>{2});

  config.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kDropLinks;
  InputCheck drop(config.formation, 1, config.controller.inputs);
  diag.stale_teammates.clear();
  EXPECT_EQ(drop.check(input_for(1, team, &scan, 5.0), &diag), std::nullopt);
  ASSERT_TRUE(drop.endpoints()[0].has_value());
  ASSERT_TRUE(drop.endpoints()[1].has_value());  // its own
  EXPECT_FALSE(drop.endpoints()[2].has_value());
  EXPECT_EQ(drop.endpoints()[0]->p_world_m, team[0]->T_world_robot.translation_m);
  EXPECT_TRUE(drop.fresh(0));
  EXPECT_FALSE(drop.fresh(1));  // its own slot is not a teammate
  EXPECT_FALSE(drop.fresh(2));
  EXPECT_TRUE(drop.leader_fresh());

  // Without a scan a follower must not move; the leader needs none.
  EXPECT_EQ(drop.check(input_for(1, team, nullptr, 5.0), &diag), SafeStopReason::kNoScan);
  InputCheck leader(config.formation, 0, config.controller.inputs);
  EXPECT_EQ(leader.check(input_for(0, team, nullptr, 5.0), &diag), std::nullopt);
}

TEST(StructureStage, IsEquationOneWithTheLeadersHeadingAsTheReference) {
  const FormationConfig config = triangle();
  auto team = team_at_rest(config, Pose2{{1.0, 2.0}, 0.4}, 0.0);
  team[1]->T_world_robot.translation_m += Eigen::Vector2d(0.3, -0.2);  // stretched off its rest place
  team[1]->linear_velocity_mps = 0.2;
  const LaserScan scan = scan_of(harness::SegmentWorld({}), team[1]->T_world_robot, 0.0);
  const ControlInput input = input_for(1, team, &scan, 0.0);
  InputCheck inputs(config.formation, 1, config.controller.inputs);
  ControlDiagnostics diag;
  ASSERT_EQ(inputs.check(input, &diag), std::nullopt);

  StructureStage(config.formation, config.gains, config.controller.link_detour, 1, config.robot.footprint)
      .compute(input, inputs, {}, &diag);
  StructureForce expected;
  compute_structure_force(config.formation, config.gains, 1, inputs.endpoints(), 0.4, &expected);
  EXPECT_EQ(diag.structure.total_world_N, expected.total_world_N);
  EXPECT_GT(diag.structure.total_world_N.norm(), 0.0);
  EXPECT_EQ(diag.damping_world_N, body_damping_force_world(team[1]->velocity_world_mps(), config.gains));
}

// Follower 2 has turned a quarter turn towards follower 1, which is 1.0 m to its left along
// the leader's heading: along its own heading follower 1 is "ahead", beyond ahead_m.
TEST(GiveWay, BesideIsJudgedAlongTheLeadersHeadingWhenTheLeaderIsFresh) {
  FormationConfig config = triangle();
  auto team = team_at_rest(config, Pose2{}, 0.0);
  team[2]->T_world_robot = Pose2{{-1.2, -0.5}, M_PI / 2.0};
  team[1]->T_world_robot = Pose2{{-1.2, 0.5}, 0.0};
  const LaserScan scan = scan_of(harness::SegmentWorld({}), team[2]->T_world_robot, 0.0);
  GiveWay give_way(config.controller.governor.give_way, config.formation, config.shape_offsets_leader_m, 2,
                   config.robot.footprint);
  ControlDiagnostics diag;

  InputCheck inputs(config.formation, 2, config.controller.inputs);
  ASSERT_EQ(inputs.check(input_for(2, team, &scan, 0.0), &diag), std::nullopt);
  EXPECT_TRUE(give_way.yields_to_teammate(input_for(2, team, &scan, 0.0), inputs));

  // The leader stale (dropped links): along its own heading follower 1 is 1.0 m ahead.
  config.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kDropLinks;
  team[0]->stamp_s = -10.0;
  InputCheck without_leader(config.formation, 2, config.controller.inputs);
  ASSERT_EQ(without_leader.check(input_for(2, team, &scan, 0.0), &diag), std::nullopt);
  EXPECT_FALSE(give_way.yields_to_teammate(input_for(2, team, &scan, 0.0), without_leader));

  // Level with it, follower 1 does not give way to follower 2, listed after it; nor does
  // anyone with giving way off.
  InputCheck first(config.formation, 1, config.controller.inputs);
  ASSERT_EQ(first.check(input_for(1, team, &scan, 0.0), &diag), std::nullopt);
  EXPECT_FALSE(GiveWay(config.controller.governor.give_way, config.formation, config.shape_offsets_leader_m, 1, config.robot.footprint)
                   .yields_to_teammate(input_for(1, team, &scan, 0.0), first));
  GiveWayOptions off = config.controller.governor.give_way;
  off.enabled = false;
  EXPECT_FALSE(GiveWay(off, config.formation, config.shape_offsets_leader_m, 2, config.robot.footprint)
                   .yields_to_teammate(input_for(2, team, &scan, 0.0), inputs));
}

// The right of way: the follower nearer the leader by more than half a footprint's length
// (0.255 m) goes first, whatever the listing; nearer level, the one listed first. A leader
// turning on the spot changes neither.
TEST(GiveWay, TheFollowerNearerTheLeaderHasTheRightOfWay) {
  const FormationConfig config = triangle();
  const auto yields = [&](RobotIndex self, const std::vector<std::optional<RobotState>>& team) {
    GiveWay give_way(config.controller.governor.give_way, config.formation, config.shape_offsets_leader_m, self,
                     config.robot.footprint);
    return gives_way(&give_way, config, self, team);
  };
  auto team = team_at_rest(config, Pose2{}, 0.0);
  team[1]->T_world_robot.translation_m = {-1.5, 0.45};
  team[2]->T_world_robot.translation_m = {-1.1, -0.45};  // 'right', listed last, 0.37 m nearer
  EXPECT_TRUE(yields(1, team));
  EXPECT_FALSE(yields(2, team));
  team[0]->T_world_robot.heading_rad = 0.6;  // the leader swung: 'left' is ahead along its heading
  EXPECT_TRUE(yields(1, team));
  EXPECT_FALSE(yields(2, team));
  team[2]->T_world_robot.translation_m = {-1.3, -0.45};  // 0.17 m nearer: level
  EXPECT_FALSE(yields(1, team));
  EXPECT_TRUE(yields(2, team));
}

// Drawing apart sideways, the pair is taking its shape back and the follower behind does
// not start to give way; once giving way, it stops only when they draw apart faster than it
// may drive while giving way (0.05 m/s).
TEST(GiveWay, APairDrawingApartSidewaysIsTakingItsShapeBack) {
  const FormationConfig config = triangle();
  GiveWay right(config.controller.governor.give_way, config.formation, config.shape_offsets_leader_m, 2,
                config.robot.footprint);
  const auto yields = [&](const std::vector<std::optional<RobotState>>& team) {
    return gives_way(&right, config, 2, team);
  };
  auto team = team_at_rest(config, Pose2{}, 0.0);
  team[1]->T_world_robot.translation_m = {-1.1, 0.5};
  team[2]->T_world_robot = Pose2{{-1.5, -0.5}, -0.5};  // 0.4 m farther from the leader,
  team[2]->linear_velocity_mps = 0.1;                   // veering away from 'left' at 0.048 m/s
  EXPECT_FALSE(yields(team));
  team[2]->linear_velocity_mps = 0.0;
  EXPECT_TRUE(yields(team));
  team[2]->linear_velocity_mps = 0.1;
  EXPECT_TRUE(yields(team));  // a wobble: it keeps giving way
  team[2]->linear_velocity_mps = 0.3;  // 0.14 m/s apart
  EXPECT_FALSE(yields(team));
  team[2]->linear_velocity_mps = 0.0;
  EXPECT_TRUE(yields(team));
  team[2]->T_world_robot.translation_m = {-1.5, -1.2};  // 1.7 m apart: out of the box
  EXPECT_FALSE(yields(team));
}

// A pair beside each other always agrees: exactly one of the two gives way, over random
// placements inside each other's box and out of it (a property of the rule, for any listing).
TEST(GiveWay, OfTwoFollowersBesideEachOtherExactlyOneGivesWay) {
  const FormationConfig config = triangle();
  const GiveWayOptions& options = config.controller.governor.give_way;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> along(-1.2, 1.2), across(-2.0, 2.0), heading(-M_PI, M_PI);
  int beside = 0;
  for (int trial = 0; trial < 500; ++trial) {
    auto team = team_at_rest(config, Pose2{{0.0, 0.0}, heading(random)}, 0.0);
    const Pose2 frame{{along(random) - 1.5, 0.0}, team[0]->T_world_robot.heading_rad};
    team[1]->T_world_robot = Pose2{frame.transform_point({0.0, across(random)}), heading(random)};
    team[2]->T_world_robot = Pose2{frame.transform_point({along(random), across(random)}), heading(random)};
    const Eigen::Vector2d q =
        frame.rotate_to_child(team[2]->T_world_robot.translation_m - team[1]->T_world_robot.translation_m);
    int yielding = 0;
    for (RobotIndex self : {RobotIndex{1}, RobotIndex{2}}) {
      GiveWay give_way(options, config.formation, config.shape_offsets_leader_m, self, config.robot.footprint);
      yielding += gives_way(&give_way, config, self, team);
    }
    const bool in_box = std::abs(q.x()) < options.along_m && std::abs(q.y()) < options.side_m;
    beside += in_box;
    EXPECT_EQ(yielding, in_box ? 1 : 0) << trial << ": q " << q.transpose();
  }
  EXPECT_GT(beside, 100);
}

// A compact line: followers 1.0 m apart at rest do not give way to each other (they would
// crawl from the start); squeezed to less than their rest distance less half a width, they
// do. The triangle's followers, 1.8 m apart, keep the whole 1.5 m.
TEST(GiveWay, TheBoxFollowsThePairsRestDistance) {
  const FormationConfig line = parse_formation_config(R"(
formation:
  robots: [leader, a, b]
  leader: leader
  shape: {leader: [0.0, 0.0], a: [0.0, 1.0], b: [0.0, 2.0]}
  links: [{robots: [leader, a]}, {robots: [leader, b]}, {robots: [a, b], kind: linear}]
)", "line.yaml");
  GiveWay give_way(line.controller.governor.give_way, line.formation, line.shape_offsets_leader_m, 2,
                   line.robot.footprint);
  EXPECT_DOUBLE_EQ(give_way.side_of(1), 1.0 - 0.25);
  auto team = team_at_rest(line, Pose2{}, 0.0);
  const LaserScan scan = scan_of(harness::SegmentWorld({}), team[2]->T_world_robot, 0.0);
  InputCheck inputs(line.formation, 2, line.controller.inputs);
  ControlDiagnostics diag;
  ASSERT_EQ(inputs.check(input_for(2, team, &scan, 0.0), &diag), std::nullopt);
  EXPECT_FALSE(give_way.yields_to_teammate(input_for(2, team, &scan, 0.0), inputs));  // at rest
  team[2]->T_world_robot.translation_m.y() = 1.7;  // squeezed to 0.7 m
  EXPECT_TRUE(give_way.yields_to_teammate(input_for(2, team, &scan, 0.0), inputs));

  const FormationConfig config = triangle();
  EXPECT_DOUBLE_EQ(GiveWay(config.controller.governor.give_way, config.formation, config.shape_offsets_leader_m, 2,
                           config.robot.footprint)
                       .side_of(1),
                   1.5);
}

TEST(MemoryFrame, ForgetsOnAChangeOfSourceAndOnAJumpFasterThanTheRobot) {
  const MotionLimits limits;  // 0.7 m/s, 1.5 rad/s
  MemoryFrame frame;
  ControlInput input;
  input.now_s = 0.0;
  input.own.T_world_robot = Pose2{{5.0, 5.0}, 0.0};
  EXPECT_TRUE(frame.update(input, limits).forget);  // first use: nothing to keep
  input.now_s = 0.1;
  input.own.T_world_robot = Pose2{{5.05, 5.0}, 0.0};
  const MemoryFrame::Update world = frame.update(input, limits);
  EXPECT_FALSE(world.forget);
  EXPECT_FALSE(world.odometry);
  EXPECT_EQ(world.T_memory_robot.translation_m, input.own.T_world_robot.translation_m);

  input.now_s = 0.2;
  input.T_odom_robot = Pose2{{0.0, 0.0}, 0.0};  // odometry arrives: another frame
  const MemoryFrame::Update odometry = frame.update(input, limits);
  EXPECT_TRUE(odometry.forget);
  EXPECT_TRUE(odometry.odometry);
  input.now_s = 0.3;
  input.T_odom_robot = Pose2{{0.07 + 0.24, 0.0}, 0.0};  // within 0.7 m/s x 0.1 s + 0.25 m
  EXPECT_FALSE(frame.update(input, limits).forget);
  input.now_s = 0.4;
  input.T_odom_robot = Pose2{{0.31 + 0.07 + 0.26, 0.0}, 0.0};  // beyond it: a reset
  EXPECT_TRUE(frame.update(input, limits).forget);
}

// The robot model is the one footprint: a longer robot stops farther from a wall ahead, and
// ND is given the same footprint by the loader.
TEST(RobotModel, TheGovernorAndNdKeepTheConfigsFootprintClear) {
  FormationConfig config = parse_formation_config(R"(
formation:
  robots: [leader, left, right]
  leader: leader
  shape: {leader: [0.0, 0.0], left: [-1.2, 0.9], right: [-1.2, -0.9]}
  links: complete
robot: {footprint: {length_m: 0.9, width_m: 0.6}}
)", "long_robots.yaml");
  EXPECT_EQ(config.robot.footprint.length_m, 0.9);
  EXPECT_EQ(config.planner.nd.footprint.length_m, 0.9);
  EXPECT_EQ(config.planner.nd.footprint.width_m, 0.6);

  // A wall across the way 1.2 m ahead of the left follower's centre.
  auto team = team_at_rest(config, Pose2{}, 0.0);
  const Pose2& T_world_left = team[1]->T_world_robot;
  const harness::SegmentWorld world({{T_world_left.transform_point({1.2, -1.0}), T_world_left.transform_point({1.2, 1.0})}});
  const LaserScan scan = scan_of(world, T_world_left, 0.0);
  for (const double length_m : {0.51, 0.9}) {
    config.robot.footprint.length_m = length_m;
    FormationController follower(config, 1);
    ControlOutput out;
    follower.step(input_for(1, team, &scan, 0.0), &out);
    EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, 1.2 - 0.5 * length_m, BrakingLimit::kArcStep_m) << length_m;
  }
}

TEST(RobotCycle, TheLeaderAloneTakesAnAttractionSource) {
  const FormationConfig config = triangle();
  EXPECT_THROW(RobotCycle(config, 0, nullptr), std::invalid_argument);
  EXPECT_THROW(RobotCycle(config, 1, std::make_unique<StraightLineAttraction>(config.attraction)),
               std::invalid_argument);
  EXPECT_NO_THROW(RobotCycle(config, 1, nullptr));
}

// The leader's planner is given no stale scan, asks to stop, and the leader brakes; with a
// fresh one it plans, and the cycle shows the plan.
TEST(RobotCycle, ALeadersStaleScanIsWithheldFromItsPlanner) {
  const FormationConfig config = triangle();
  auto planner = std::make_unique<PlannerReactor>(
      testing::free_map(40, 20, 0.5, {-5.0, -5.0}).to_occupancy_grid(), config.planner, config.robot.footprint);
  RobotCycle leader(config, 0, std::move(planner));
  leader.attraction()->set_goal({8.0, 0.0});
  auto team = team_at_rest(config, Pose2{{2.0, 0.0}, 0.0}, 10.0);
  const LaserScan stale = scan_of(harness::SegmentWorld({}), team[0]->T_world_robot,
                                  10.0 - 2.0 * config.controller.inputs.scan_timeout_s);
  ControlInput input = input_for(0, team, &stale, 10.0);
  const ControlOutput& braked = leader.step(&input);
  EXPECT_EQ(input.scan, nullptr);
  EXPECT_EQ(leader.attraction_status(), AttractionStatus::kNoScan);
  EXPECT_EQ(braked.diagnostics.safe_stop, SafeStopReason::kPlannerStop);

  const LaserScan fresh = scan_of(harness::SegmentWorld({}), team[0]->T_world_robot, 10.0);
  input = input_for(0, team, &fresh, 10.0);
  const ControlOutput& driving = leader.step(&input);
  EXPECT_EQ(leader.attraction_status(), AttractionStatus::kDriving);
  EXPECT_EQ(driving.diagnostics.safe_stop, SafeStopReason::kNone);
  ASSERT_TRUE(leader.plan().has_value());
  EXPECT_TRUE(leader.plan()->valid);
  const std::vector<Eigen::Vector2d> path_world_m = leader.plan_path_world_m();
  ASSERT_FALSE(path_world_m.empty());
  EXPECT_NEAR((path_world_m.back() - Eigen::Vector2d(8.0, 0.0)).norm(), 0.0, 0.5);
  EXPECT_FALSE(RobotCycle(config, 1, nullptr).plan().has_value());
}

}  // namespace
}  // namespace formation
