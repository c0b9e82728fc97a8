// One control cycle: the force composition of eq. 5 and 6, and the safe behaviour.
#include "formation/control/formation_controller.h"

#include <functional>
#include <limits>
#include <utility>

#include <gtest/gtest.h>

#include "formation/common/angle.h"
#include "formation/config/load_formation_config.h"
#include "formation/robot/base_response.h"
#include "harness/sim/diff_drive_robot.h"
#include "harness/sim/segment_world.h"
#include "team_states.h"

namespace formation {
namespace {

using testing::input_for;
using testing::team_at_rest;

FormationConfig triangle_config() {
  return load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
}

// The triangle without the link between the followers, which would push them apart: only
// the leader pulls.
FormationConfig triangle_without_rear_link() {
  return parse_formation_config(R"(
formation:
  robots: [leader, left, right]
  leader: leader
  shape: {leader: [0.0, 0.0], left: [-1.2, 0.9], right: [-1.2, -0.9]}
  links: [{robots: [leader, left]}, {robots: [leader, right]}]
)", "triangle_without_rear_link.yaml");
}

LaserScan empty_scan(double stamp_s) {
  return harness::SegmentWorld({}).scan(Pose2{}, harness::LaserSpec{}, stamp_s);
}

// The scenarios' laser: 180 degrees, 0.16 m ahead of the robot's centre.
harness::LaserSpec forward_laser() {
  harness::LaserSpec laser;
  laser.T_robot_sensor = Pose2{{0.16, 0.0}, 0.0};
  return laser;
}

// A wall 2 cm beside the left front of a robot at `p_world_m` heading along world x: from
// 0.1 to 0.3 m ahead of its centre, 0.27 m to its left.
harness::SegmentWorld wall_beside_left_front(const Eigen::Vector2d& p_world_m) {
  const Eigen::Vector2d from = p_world_m + Eigen::Vector2d(0.1, 0.27);
  const Eigen::Vector2d to = p_world_m + Eigen::Vector2d(0.3, 0.27);
  return harness::SegmentWorld({{from, to}});
}

// One cycle of a fresh controller of robot `self`, its laser showing nothing, at `now_s`.
ControlOutput first_cycle_with_an_empty_scan(const FormationConfig& config, RobotIndex self,
                                             const std::vector<std::optional<RobotState>>& team, double now_s) {
  FormationController controller(config, self);
  ControlOutput out;
  const LaserScan scan = empty_scan(now_s);
  controller.step(input_for(self, team, &scan, now_s), &out);
  return out;
}

// Steps robot `self`'s controller once every 0.1 s for `cycles` cycles from `start_s`, with
// `team` and `scan` stamped with each cycle's time; returns every cycle's output.
std::vector<ControlOutput> run_cycles(FormationController* controller, RobotIndex self,
                                      std::vector<std::optional<RobotState>> team, LaserScan scan,
                                      double start_s, int cycles) {
  std::vector<ControlOutput> outputs(cycles);
  for (int k = 0; k < cycles; ++k) {
    const double now = start_s + 0.1 * k;
    for (auto& state : team) state->stamp_s = now;
    scan.stamp_s = now;
    controller->step(input_for(self, team, &scan, now), &outputs[k]);
  }
  return outputs;
}

TEST(FormationController, FollowerAtRestShapeInFreeSpaceFeelsNoForceAndStays) {
  const FormationConfig config = triangle_config();
  const auto team = team_at_rest(config, Pose2{{2.0, 1.0}, 0.4}, 10.0);
  const LaserScan scan = empty_scan(10.0);
  FormationController controller(config, 1);
  ControlOutput out;
  controller.step(input_for(1, team, &scan, 10.0), &out);
  EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  EXPECT_NEAR(out.diagnostics.total_world_N.norm(), 0.0, 1e-9);
  EXPECT_EQ(out.command.linear_mps, 0.0);
  EXPECT_EQ(out.command.angular_radps, 0.0);
}

TEST(FormationController, FollowerTotalIsStructurePlusDampingPlusEnvironment) {
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 5.0);
  team[1]->T_world_robot.translation_m += Eigen::Vector2d(-0.3, 0.2);
  team[1]->linear_velocity_mps = 0.2;
  // A wall 0.6 m to the follower's left.
  const Eigen::Vector2d p = team[1]->T_world_robot.translation_m;
  const harness::SegmentWorld world({{{p.x() - 3.0, p.y() + 0.6}, {p.x() + 3.0, p.y() + 0.6}}});
  const LaserScan scan = world.scan(team[1]->T_world_robot, harness::LaserSpec{}, 5.0);
  FormationController controller(config, 1);
  ControlOutput out;
  controller.step(input_for(1, team, &scan, 5.0), &out);
  const ControlDiagnostics& d = out.diagnostics;
  ASSERT_EQ(d.safe_stop, SafeStopReason::kNone);
  EXPECT_FALSE(d.environment.influential.empty());
  EXPECT_LT(d.environment_world_N.y(), 0.0);  // pushed away from the wall on the left
  EXPECT_LT(d.damping_world_N.x(), 0.0);      // opposes the forward motion
  const Eigen::Vector2d sum = d.structure.total_world_N + d.damping_world_N + d.environment_world_N;
  ASSERT_FALSE(d.total_saturated);
  EXPECT_NEAR((d.total_world_N - sum).norm(), 0.0, 1e-9);
  EXPECT_NEAR((d.total_robot_N - team[1]->T_world_robot.rotate_to_child(sum)).norm(), 0.0, 1e-9);
}

TEST(BrakingLimit, FreeDistanceAheadCountsOnlyTheStripTheFootprintSweeps) {
  const Footprint options = RobotModel{}.footprint;  // 0.51 m x 0.50 m
  ScanPoints points;
  points.points_robot_m = {{1.0, 0.3}, {2.0, 0.0}, {-1.0, 0.0}, {0.9, -0.24}};
  // (1.0, 0.3) is beside the strip, (-1, 0) behind; (0.9, -0.24) is the nearest in it.
  EXPECT_NEAR(free_distance_ahead_m(points, {0.0}, options), 0.9 - 0.255, 1e-12);
  points.points_robot_m = {{0.1, 0.0}};  // inside the footprint already
  EXPECT_EQ(free_distance_ahead_m(points, {0.0}, options), 0.0);
  points.points_robot_m.clear();
  EXPECT_TRUE(std::isinf(free_distance_ahead_m(points, {0.0}, options)));
}

// A wall 0.35 m to the right of the robot's centre, parallel to its heading: 0.10 m beside
// its footprint. Straight on, or turning away, the robot never reaches it; turning towards
// it, the braking limit sees it. On an arc the strip straight ahead still counts.
TEST(BrakingLimit, FreeDistanceAheadFollowsTheArcTheRobotTurnsOn) {
  const Footprint options = RobotModel{}.footprint;
  ScanPoints points;
  for (int i = 1; i <= 200; ++i) points.points_robot_m.emplace_back(0.01 * i, -0.35);
  EXPECT_TRUE(std::isinf(free_distance_ahead_m(points, {0.0}, options)));
  EXPECT_TRUE(std::isinf(free_distance_ahead_m(points, {1.0}, options)));
  const double towards_m = free_distance_ahead_m(points, {-1.0}, options);
  EXPECT_GT(towards_m, 0.0);
  EXPECT_LT(towards_m, 0.5);
  points.points_robot_m.emplace_back(0.5, 0.0);  // in the strip straight ahead
  EXPECT_LE(free_distance_ahead_m(points, {1.0}, options), 0.5 - 0.255);
}

// The fastest forward speed v that, driven for one control period and the command's latency
// T and then braked at a, stops within `room_m`: v T + v^2 / (2 a) = room.
double stopping_speed_mps(const FormationConfig& config, double room_m) {
  const double a = config.robot.limits.max_linear_accel_mps2;
  const double T = config.controller.control_period_s + config.robot.command_latency_s;
  return std::sqrt(a * a * T * T + 2.0 * a * room_m) - a * T;
}

// A follower far behind its rest place, pulled forward at the link bound, with a teammate's
// back 0.5 m in front of its footprint: the forward command never exceeds what stops it
// stop_margin_m short of it, one control period late at its acceleration limit.
TEST(BrakingLimit, PulledFollowerDoesNotOutrunItsStoppingDistance) {
  FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  team[1]->T_world_robot.translation_m += Eigen::Vector2d(-2.0, 0.0);
  team[1]->linear_velocity_mps = 0.6;
  const Eigen::Vector2d p = team[1]->T_world_robot.translation_m;
  const double front = p.x() + 0.255 + 0.5;  // the obstacle's face, 0.5 m ahead of the footprint
  const harness::SegmentWorld world({{{front, p.y() - 0.3}, {front, p.y() + 0.3}}});
  const LaserScan scan = world.scan(team[1]->T_world_robot, harness::LaserSpec{}, 1.0);
  const double bound = stopping_speed_mps(config, 0.5 - 0.15);
  for (const bool limit : {true, false}) {
    config.controller.governor.braking_limit.enabled = limit;
    FormationController controller(config, 1);
    // Two seconds of cycles: the generator accelerates from rest under the pull.
    const std::vector<ControlOutput> outputs = run_cycles(&controller, 1, team, scan, 1.0, 20);
    double fastest = 0.0;
    for (const ControlOutput& out : outputs) {
      ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
      fastest = std::max(fastest, out.command.linear_mps);
    }
    const ControlOutput& out = outputs.back();
    if (limit) {
      EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, 0.5, 0.02);
      EXPECT_LE(fastest, bound + 1e-9);
      EXPECT_GT(fastest, 0.9 * bound);  // and it does drive up to it
    } else {
      EXPECT_GT(fastest, bound);  // the structure alone would drive on
    }
  }
}

// A follower 0.8 m ahead of its rest place, in free space: its springs pull it straight
// back. It stops rather than backs up blind, unless asked to drive backward, when it
// reverses at up to max_reverse_mps.
TEST(FormationController, AFollowerPulledBackwardDoesNotReverseUnlessAllowed) {
  FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  team[1]->T_world_robot.translation_m += Eigen::Vector2d(0.8, 0.0);
  for (const bool backward : {false, true}) {
    config.controller.drive_backward = backward;
    FormationController controller(config, 1);
    double slowest = 0.0;
    for (const ControlOutput& out : run_cycles(&controller, 1, team, empty_scan(1.0), 1.0, 20)) {
      ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
      ASSERT_LT(out.diagnostics.total_robot_N.x(), 0.0);
      slowest = std::min(slowest, out.command.linear_mps);
    }
    if (backward) {
      EXPECT_LT(slowest, -0.1);
      EXPECT_GE(slowest, -config.robot.limits.max_reverse_mps);
    } else {
      EXPECT_EQ(slowest, 0.0);
    }
  }
}

// 'left' half a metre behind its place, facing straight away from where its force pulls
// it. Eq. 11 turns it by the force's lateral part, which is nothing: without the turn
// round it never moves. With it, it turns round after the wait and takes its place. The
// follower moves as commanded, cycle by cycle (0.1 s).
TEST(TurnRound, AFollowerWithItsForceStraightBehindTurnsRoundAndTakesItsPlace) {
  for (const bool turn_round : {true, false}) {
    FormationConfig config = triangle_config();
    config.controller.turn_round.enabled = turn_round;
    auto team = team_at_rest(config, Pose2{}, 0.0);
    const Eigen::Vector2d place = team[1]->T_world_robot.translation_m;
    team[1]->T_world_robot = Pose2{place - Eigen::Vector2d(0.5, 0.0), 0.0};
    const Eigen::Vector2d pull_world_N = first_cycle_with_an_empty_scan(config, 1, team, 0.0).diagnostics.total_world_N;
    team[1]->T_world_robot.heading_rad = std::atan2(pull_world_N.y(), pull_world_N.x()) + M_PI;
    FormationController controller(config, 1);
    ControlOutput out;
    bool turned = false;
    for (int k = 0; k < 300; ++k) {
      const double now = 0.1 * k;
      for (auto& state : team) state->stamp_s = now;
      const LaserScan scan = empty_scan(now);
      controller.step(input_for(1, team, &scan, now), &out);
      ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone) << k;
      turned |= out.diagnostics.turning_round;
      team[1]->T_world_robot = integrate_unicycle(team[1]->T_world_robot, out.command, 0.1);
    }
    const double heading_deg = std::abs(rad_to_deg(wrap_angle(team[1]->T_world_robot.heading_rad)));
    if (turn_round) {
      EXPECT_TRUE(turned);
      EXPECT_LT(heading_deg, 45.0);
      EXPECT_LT((team[1]->T_world_robot.translation_m - place).norm(), 0.2);
    } else {
      EXPECT_FALSE(turned);
      EXPECT_GT(heading_deg, 135.0);
      EXPECT_NEAR((team[1]->T_world_robot.translation_m - place).norm(), 0.5, 0.01);
    }
  }
}

// 'right' (listed after 'left') pulled forward at the link bound: it holds back to the
// give-way speed while 'left' is beside it and nearer the leader, and not in the rest shape
// (1.8 m apart), nor when 'left' is well ahead or 'right' itself is the nearer.
TEST(GiveWay, AFollowerHoldsBackWhileOneWithTheRightOfWayIsBesideIt) {
  const FormationConfig config = triangle_config();
  const LaserScan scan = empty_scan(0.0);
  const auto fastest_of_right = [&](const Eigen::Vector2d& left_offset_from_right) {
    auto team = team_at_rest(config, Pose2{}, 0.0);
    team[2]->T_world_robot.translation_m += Eigen::Vector2d(-2.0, 0.0);  // far behind: pulled
    team[1]->T_world_robot.translation_m = team[2]->T_world_robot.translation_m + left_offset_from_right;
    FormationController controller(config, 2);
    double fastest = 0.0;
    bool giving_way = false;
    for (const ControlOutput& out : run_cycles(&controller, 2, team, scan, 0.0, 30)) {
      fastest = std::max(fastest, out.command.linear_mps);
      giving_way = giving_way || out.diagnostics.giving_way;
    }
    return std::make_pair(fastest, giving_way);
  };
  const auto beside = fastest_of_right({0.3, 1.0});
  EXPECT_TRUE(beside.second);
  EXPECT_LE(beside.first, config.controller.governor.give_way.speed_mps + 1e-12);
  const auto rest_width = fastest_of_right({0.0, 1.8});
  EXPECT_FALSE(rest_width.second);
  EXPECT_GT(rest_width.first, 0.2);
  const auto well_ahead = fastest_of_right({1.5, 0.5});
  EXPECT_FALSE(well_ahead.second);
  const auto left_behind = fastest_of_right({-0.5, 1.0});  // 'right' 0.4 m nearer the leader
  EXPECT_FALSE(left_behind.second);
  EXPECT_GT(left_behind.first, config.controller.governor.give_way.speed_mps);
}

// 'right' 1 m ahead of the leader (pulled back, it may not reverse: it stays), a wall
// ahead at 45 degrees, its line 0.42 m to the robot's right-front, whose near end, robot
// frame (0.65, 0.05), is not between it and the leader behind: past that wall, the
// follower is pushed off its line, half of it back (-x, along the leader's heading).
// Still for the stall time, it is relieved, and the wall pushes it only across the
// leader's heading.
TEST(StallRelief, AStalledFollowerIsPushedOnlyAcrossByAWallItIsPast) {
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 0.0);
  team[2]->T_world_robot = Pose2{{1.0, 0.0}, 0.0};
  const harness::SegmentWorld world({{{1.654, 0.054}, {2.361, 0.761}}});
  const LaserScan scan = world.scan(team[2]->T_world_robot, forward_laser(), 0.0);
  for (const bool relief_on : {true, false}) {
    FormationConfig options = config;
    options.controller.governor.stall_relief.enabled = relief_on;
    FormationController controller(options, 2);
    const std::vector<ControlOutput> outputs = run_cycles(&controller, 2, team, scan, 0.0, 220);
    for (int k = 0; k < 220; ++k) {
      const ControlDiagnostics& d = outputs[k].diagnostics;
      ASSERT_EQ(d.safe_stop, SafeStopReason::kNone);
      ASSERT_FALSE(d.giving_way);
      ASSERT_EQ(d.environment.influential.size(), 1u) << k;
      // Relieved from the first cycle more than stall_time_s (12 s) after the first.
      const bool relieved = relief_on && 0.1 * k > config.controller.governor.stall_relief.stall_time_s + 1e-9;
      ASSERT_EQ(d.stall_relief, relieved) << k;
      if (relieved) {
        EXPECT_NEAR(d.environment_world_N.x(), 0.0, 1e-9) << k;
        EXPECT_GT(d.environment_world_N.y(), 1.0) << k;  // still off the wall's line
      } else {
        EXPECT_LT(d.environment_world_N.x(), -1.0) << k;
      }
    }
  }
}

// 'right' drives 1 m straight in along world x, 2 cm a cycle, to x = 0 and stays there,
// giving way to 'left' 1 m beside it; then it turns a quarter turn on the spot, or not.
// Left as it is, it stalls while giving way and, 12 s on, backs off: straight back, at the
// 0.1 m/s the options allow, over the half metre of its own track the back-off may use.
// Turned, its back faces ground its footprint never covered, so it does not back off; nor
// with back-off turned off.
std::vector<ControlOutput> drive_in_and_wait(const FormationConfig& config, bool turn_at_the_end) {
  auto team = team_at_rest(config, Pose2{{1.2, 0.9}, 0.0}, 0.0);  // 'right' at the origin
  FormationController controller(config, 2);
  std::vector<ControlOutput> outputs(300);
  for (int k = 0; k < 300; ++k) {
    const double now = 0.1 * k;
    const double heading = turn_at_the_end ? deg_to_rad(2.0 * std::clamp(k - 50, 0, 45)) : 0.0;
    team[2]->T_world_robot = Pose2{{std::min(0.0, -1.0 + 0.02 * k), 0.0}, heading};
    team[1]->T_world_robot = Pose2{{0.0, 1.0}, 0.0};
    for (auto& state : team) state->stamp_s = now;
    const LaserScan scan = empty_scan(now);
    controller.step(input_for(2, team, &scan, now), &outputs[k]);
  }
  return outputs;
}

TEST(StallRelief, AFollowerStalledWhileGivingWayBacksOffOverItsOwnTrack) {
  const FormationConfig config = triangle_config();
  ASSERT_TRUE(config.controller.governor.stall_relief.back_off);  // on by default
  const std::vector<ControlOutput> outputs = drive_in_and_wait(config, false);
  std::optional<double> first_s;
  for (int k = 0; k < 300; ++k) {
    const ControlDiagnostics& d = outputs[k].diagnostics;
    ASSERT_EQ(d.safe_stop, SafeStopReason::kNone) << k;
    if (k >= 11) {
      ASSERT_TRUE(d.giving_way) << k;  // 'left' less than 0.8 m ahead from x = -0.78 m
    }
    if (!d.stall_back_off) {
      ASSERT_FALSE(first_s.has_value()) << k;  // nothing ends it: 'right' is not moved here
      continue;
    }
    if (!first_s) first_s = 0.1 * k;
    EXPECT_NEAR(d.back_off_room_m, config.controller.governor.stall_relief.back_off_distance_m, 1e-9) << k;
    EXPECT_LE(outputs[k].command.linear_mps, 0.0) << k;
    EXPECT_GE(outputs[k].command.linear_mps, -config.controller.governor.stall_relief.back_off_speed_mps - 1e-12) << k;
    // It stops the turn its forces had it on before it backs, then backs straight.
    EXPECT_TRUE(d.motion.state.angular_radps == 0.0 || d.motion.state.linear_mps == 0.0) << k;
  }
  // Its clock last restarted in the last 0.25 m of its way in (from t = 3.75 s to 5 s), and
  // it backs off on the first cycle more than stall_time_s (12 s) after that.
  ASSERT_TRUE(first_s.has_value());
  EXPECT_GT(*first_s, 3.75 + config.controller.governor.stall_relief.stall_time_s);
  EXPECT_LE(*first_s, 5.0 + config.controller.governor.stall_relief.stall_time_s + 0.1 + 1e-9);
  EXPECT_DOUBLE_EQ(outputs.back().command.linear_mps, -config.controller.governor.stall_relief.back_off_speed_mps);

  for (const bool turned : {true, false}) {
    FormationConfig options = config;
    options.controller.governor.stall_relief.back_off = turned;  // turned with back-off on, or straight with it off
    for (const ControlOutput& out : drive_in_and_wait(options, turned)) {
      EXPECT_FALSE(out.diagnostics.stall_back_off);
      EXPECT_GE(out.command.linear_mps, 0.0);
    }
  }
}

// 'right' comes in along a right-hand arc of 0.5 m radius, 2 cm a cycle, to the origin,
// heading along x, and waits there giving way to 'left' 1 m beside it. Straight back its
// rear would leave the ground its footprint covered at once; back along the arc through
// where it was half a metre ago (the arc it came along) it has room. So it backs off along
// that arc: its yaw rate is the arc's curvature times its reverse speed. (Each cycle's
// pose is kept, 2.3 degrees from the last, and the way back is looked at on them: between
// kept poses, an arc's outer corners pass a few millimetres outside both.)
TEST(StallRelief, AFollowerThatCameAlongAnArcBacksOffAlongIt) {
  const FormationConfig config = triangle_config();
  constexpr double kRadius_m = 0.5;
  auto team = team_at_rest(config, Pose2{{1.2, 0.9}, 0.0}, 0.0);
  FormationController controller(config, 2);
  std::optional<ControlOutput> backing;
  for (int k = 0; k < 300; ++k) {
    const double now = 0.1 * k;
    const double a = std::min(0.0, -1.2 + 0.02 * k / kRadius_m);  // from -1.2 rad to 0
    team[2]->T_world_robot = Pose2{{kRadius_m * std::sin(a), kRadius_m * (std::cos(a) - 1.0)}, -a};
    team[1]->T_world_robot = Pose2{{0.0, 1.0}, 0.0};
    for (auto& state : team) state->stamp_s = now;
    const LaserScan scan = empty_scan(now);
    ControlOutput out;
    controller.step(input_for(2, team, &scan, now), &out);
    if (out.diagnostics.stall_back_off) backing = out;
  }
  ASSERT_TRUE(backing.has_value());  // nothing ends it: 'right' is not moved here
  const ControlDiagnostics& d = backing->diagnostics;
  EXPECT_NEAR(d.back_off_curvature_per_m, -1.0 / kRadius_m, 0.02);
  EXPECT_GT(d.back_off_room_m, 0.3);
  EXPECT_DOUBLE_EQ(backing->command.linear_mps, -config.controller.governor.stall_relief.back_off_speed_mps);
  EXPECT_NEAR(backing->command.angular_radps, d.back_off_curvature_per_m * backing->command.linear_mps, 1e-12);
}

// Beside is judged along the leader's heading: 'right' turned 40 degrees towards 'left',
// which is 0.3 m ahead and 1.0 m to the side along the leader's way, has it 0.87 m ahead
// in its own frame, but still gives way.
TEST(GiveWay, BesideIsMeasuredAlongTheLeadersHeading) {
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  team[2]->T_world_robot.heading_rad = deg_to_rad(40.0);
  team[1]->T_world_robot.translation_m = team[2]->T_world_robot.translation_m + Eigen::Vector2d(0.3, 1.0);
  const LaserScan scan = empty_scan(1.0);
  FormationController controller(config, 2);
  ControlOutput out;
  controller.step(input_for(2, team, &scan, 1.0), &out);
  EXPECT_TRUE(out.diagnostics.giving_way);
  // With the leader stale, its own heading is all it has: 'left' is then ahead.
  auto stale = team;
  stale[0]->stamp_s = 1.0 - 2.0 * config.controller.inputs.teammate_timeout_s;
  FormationConfig dropping = config;
  dropping.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kDropLinks;
  FormationController dropping_controller(dropping, 2);
  dropping_controller.step(input_for(2, stale, &scan, 1.0), &out);
  ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  EXPECT_FALSE(out.diagnostics.giving_way);
}

// A teammate the laser does not show (the scan is empty) but the radio does, 1.2 m ahead:
// its footprint, widened by the stop margin (0.15 m) on every side, is in the way, so the
// follower pulled forward drives no faster than stops it short of that.
TEST(BrakingLimit, ATeammatesFootprintFromTheRadioIsInTheWay) {
  for (const double latency_s : {0.0, 0.2}) {
    FormationConfig config = triangle_without_rear_link();
    // A command that reaches the motors late lets the last one drive on meanwhile: the
    // bound falls with the latency (stopping_speed_mps counts it).
    config.robot.command_latency_s = latency_s;
    auto team = team_at_rest(config, Pose2{}, 1.0);
    team[2]->T_world_robot.translation_m += Eigen::Vector2d(-2.0, 0.0);  // far behind: pulled
    team[1]->T_world_robot = Pose2{team[2]->T_world_robot.translation_m + Eigen::Vector2d(1.2, 0.0), 0.0};
    const double free_m = 1.2 - (0.255 + 0.15) - 0.255;
    const double bound = stopping_speed_mps(config, free_m - 0.15);
    FormationController controller(config, 2);
    const std::vector<ControlOutput> outputs = run_cycles(&controller, 2, team, empty_scan(1.0), 1.0, 20);
    double fastest = 0.0;
    for (const ControlOutput& out : outputs) {
      ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
      fastest = std::max(fastest, out.command.linear_mps);
    }
    const ControlOutput& out = outputs.back();
    // Straight ahead exactly; along an arc short by less than its 0.02 m step.
    EXPECT_LE(out.diagnostics.free_distance_ahead_m, free_m + 1e-9);
    EXPECT_GT(out.diagnostics.free_distance_ahead_m, free_m - 0.02 - 1e-9);
    EXPECT_LE(fastest, bound + 1e-9);
    EXPECT_GT(fastest, 0.5 * bound);
    if (latency_s > 0.0) {
      FormationConfig on_time = config;
      on_time.robot.command_latency_s = 0.0;
      EXPECT_LT(bound, stopping_speed_mps(on_time, free_m - 0.15) - 0.02);
    }
  }
}

// The same teammate 1.2 m ahead, now driving at 0.4 m/s and heard 0.3 s ago. Coming
// towards the robot, its zone reaches out over the way it goes before it can have stopped:
// 0.4 m/s for the report's age and a control period, then braking at 0.5 m/s^2,
// 0.4 (0.3 + 0.1) + 0.4^2 / (2 0.5) = 0.32 m. Driving away, it takes nothing more.
TEST(BrakingLimit, AnApproachingTeammatesZoneReachesOverTheWayItGoesBeforeItCanStop) {
  const FormationConfig config = triangle_without_rear_link();
  const double still_free_m = 1.2 - (0.255 + 0.15) - 0.255;
  for (const double heading_rad : {M_PI, 0.0}) {
    auto team = team_at_rest(config, Pose2{}, 1.3);
    team[2]->T_world_robot.translation_m += Eigen::Vector2d(-2.0, 0.0);
    team[1]->T_world_robot = Pose2{team[2]->T_world_robot.translation_m + Eigen::Vector2d(1.2, 0.0), heading_rad};
    team[1]->linear_velocity_mps = 0.4;
    team[1]->stamp_s = 1.0;
    const ControlOutput out = first_cycle_with_an_empty_scan(config, 2, team, 1.3);
    ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    const double expected_m = heading_rad == 0.0 ? still_free_m : still_free_m - 0.32;
    EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, expected_m, 1e-9) << "heading " << heading_rad;
  }
}

// The still teammate 1.2 m ahead, with both estimates uncertain: own 0.06 m, teammate's
// 0.08 m (one sigma per axis), 0.10 m for the two together. The zone's margin is three
// of those (teammate_position_sigmas), 0.30 m, where the stop margin alone was 0.15 m;
// two sigmas (0.20 m) and one (0.10 m, less than the stop margin) give 0.20 and 0.15.
TEST(BrakingLimit, ATeammatesZoneWidensWithTheTwoEstimatesUncertainty) {
  FormationConfig config = triangle_without_rear_link();
  for (const auto& [sigmas, margin_m] : {std::pair{3.0, 0.30}, std::pair{2.0, 0.20}, std::pair{1.0, 0.15}}) {
    config.controller.governor.braking_limit.teammate_position_sigmas = sigmas;
    auto team = team_at_rest(config, Pose2{}, 1.0);
    team[2]->T_world_robot.translation_m += Eigen::Vector2d(-2.0, 0.0);
    team[2]->position_sigma_m = 0.06;
    team[1]->T_world_robot = Pose2{team[2]->T_world_robot.translation_m + Eigen::Vector2d(1.2, 0.0), 0.0};
    team[1]->position_sigma_m = 0.08;
    const ControlOutput out = first_cycle_with_an_empty_scan(config, 2, team, 1.0);
    ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, 1.2 - (0.255 + margin_m) - 0.255, 1e-9) << sigmas << " sigmas";
  }
}

// A follower at full speed straight ahead. Its leader then moves to pull it to the right
// front, where the radio puts a teammate whose zone's edge is 0.02 m off the follower's
// right side, from 0.24 m ahead of its front on. Any arc to the right meets that zone
// sooner than the follower could stop from the speed it can brake to in one cycle, while
// straight on it can go, so it holds its straight arc. With the teammate away,
// the same pull turns it right.
TEST(BrakingLimit, ARobotHoldsItsArcRatherThanTurnOntoOneItCannotStopOn) {
  const FormationConfig config = triangle_without_rear_link();
  const LaserScan scan = empty_scan(1.0);
  for (const bool teammate_in_the_way : {true, false}) {
    FormationController controller(config, 2);
    auto team = team_at_rest(config, Pose2{}, 1.0);
    team[2]->T_world_robot.translation_m += Eigen::Vector2d(-2.0, 0.0);
    const std::vector<ControlOutput> speeding = run_cycles(&controller, 2, team, scan, 1.0, 20);
    const double speed_mps = speeding.back().command.linear_mps;
    ASSERT_NEAR(speed_mps, config.robot.limits.max_forward_mps, 1e-9);
    ASSERT_GE(speeding.back().command.angular_radps, 0.0);  // straight, or slightly left
    ASSERT_LT(speeding.back().command.angular_radps, 0.1);
    team[0]->T_world_robot.translation_m += Eigen::Vector2d(0.0, -1.5);
    if (teammate_in_the_way) {
      // Zone: centre 0.9 m ahead and 0.67 m right; 0.81 m long, 0.80 m wide.
      team[1]->T_world_robot = Pose2{team[2]->T_world_robot.translation_m + Eigen::Vector2d(0.9, -0.67), 0.0};
    }
    const ControlOutput out = run_cycles(&controller, 2, team, scan, 3.0, 1).back();
    ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    if (teammate_in_the_way) {
      EXPECT_GE(out.command.angular_radps, 0.0);
    } else {
      EXPECT_LT(out.command.angular_radps, -0.1);
    }
  }
}

// A teammate 0.71 m to the left, level with the robot: its widened footprint (0.40 m half
// width) comes within the robot's corners' circle (0.357 m), so a strong pull to the left
// turns the robot only as fast as stops it 3 degrees before a corner swings into it, going
// on for a control period and the actuators' time constant, then braking at the angular
// acceleration limit: w (T + tau) + w^2 / (2 alpha) = free angle - 3 degrees.
TEST(BrakingLimit, TurningInPlaceStopsShortOfATeammateBeside) {
  const FormationConfig config = triangle_without_rear_link();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  team[2]->T_world_robot = Pose2{{-1.2, -0.9}, 0.0};
  team[1]->T_world_robot = Pose2{{-1.2, -0.19}, 0.0};
  team[0]->T_world_robot = Pose2{{-1.2, 3.0}, M_PI / 2.0};  // the leader pulls it to the left
  FormationController controller(config, 2);
  ControlOutput out;
  const LaserScan scan = empty_scan(1.0);
  controller.step(input_for(2, team, &scan, 1.0), &out);
  ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  const double free_rad = out.diagnostics.free_turn_left_rad;
  EXPECT_LT(free_rad, M_PI / 2.0);
  EXPECT_LT(out.diagnostics.free_turn_right_rad, M_PI / 2.0);
  const double alpha = config.robot.limits.max_angular_accel_radps2;
  const double aT = alpha * (config.controller.control_period_s + config.robot.actuator_time_constant_s);
  const double cap_radps = std::sqrt(aT * aT + 2.0 * alpha * (free_rad - deg_to_rad(3.0))) - aT;
  // Held in place (the robots do not move here), the pull stays and the turn rate rises
  // to the cap, never above it.
  for (const ControlOutput& later : run_cycles(&controller, 2, team, scan, 1.1, 39)) {
    EXPECT_LE(later.command.angular_radps, cap_radps + 1e-9);
    out = later;
  }
  EXPECT_NEAR(out.command.angular_radps, cap_radps, 1e-9);
}

// A teammate 0.75 m beside, the robot free to turn: a simulated Pioneer whose wheels lag
// the command by 0.15 s (harness::DiffDriveRobot, held in place: only its turn is driven)
// stops its turn in place before a corner meets the teammate's zone. Turning on the spot,
// the free angle shrinks by the angle turned, so the turn must stay below the first one.
TEST(BrakingLimit, TurningInPlaceAllowsForTheActuatorsLag) {
  const auto turned_into_free_angle = [](double assumed_time_constant_s) {
    FormationConfig config = triangle_without_rear_link();
    config.robot.actuator_time_constant_s = assumed_time_constant_s;
    auto team = team_at_rest(config, Pose2{}, 1.0);
    team[2]->T_world_robot = Pose2{{-1.2, -0.9}, 0.0};
    team[1]->T_world_robot = Pose2{{-1.2, -0.15}, 0.0};
    team[0]->T_world_robot = Pose2{{-1.2, 3.0}, M_PI / 2.0};
    formation::RobotModel simulated = config.robot;
    simulated.actuator_time_constant_s = 0.15;
    harness::DiffDriveRobot robot(team[2]->T_world_robot, simulated);
    FormationController controller(config, 2);
    const LaserScan scan = empty_scan(1.0);
    double first_free_rad = -1.0;
    for (int k = 0; k < 40; ++k) {
      const double now = 1.0 + 0.1 * k;
      for (auto& state : team) state->stamp_s = now;
      team[2]->T_world_robot = robot.pose();
      team[2]->angular_velocity_radps = robot.velocity().angular_radps;
      LaserScan stamped = scan;
      stamped.stamp_s = now;
      ControlOutput out;
      controller.step(input_for(2, team, &stamped, now), &out);
      EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
      if (k == 0) first_free_rad = out.diagnostics.free_turn_left_rad;
      robot.command({0.0, out.command.angular_radps});
      for (int i = 0; i < 10; ++i) robot.step(0.01);
    }
    for (int i = 0; i < 300; ++i) robot.step(0.01);  // the turn runs out
    EXPECT_LT(first_free_rad, M_PI / 2.0);
    return wrap_angle(robot.pose().heading_rad) / first_free_rad;
  };
  EXPECT_LT(turned_into_free_angle(0.15), 1.0);
  // A model without the lag still stops short: the stopping sweep follows the turn from
  // the yaw rate the robot reports, which the lag keeps up after the command came down.
  EXPECT_LT(turned_into_free_angle(0.0), 1.0);
}

// A wall 2 cm beside the robot's left front, seen, then out of the laser's view once the
// robot has turned a quarter to the right: behind the sensor's line, within reach of the
// rear left corner. Remembered, it holds a turn back to the left to a few degrees (the
// corner meets its nearest seen point, robot frame (-0.27, 0.16), after 4.7 degrees);
// forgotten (no memory), the robot would swing round freely.
TEST(BrakingLimit, TurningInPlaceStopsShortOfAWallSeenBeforeTheRobotTurnedAway) {
  const harness::LaserSpec laser = forward_laser();
  const auto free_turn_left_after_turning_away = [&](double memory_s) {
    FormationConfig config = triangle_config();
    config.controller.governor.braking_limit.return_memory_s = memory_s;
    auto team = team_at_rest(config, Pose2{}, 1.0);
    const harness::SegmentWorld world = wall_beside_left_front(team[2]->T_world_robot.translation_m);
    FormationController controller(config, 2);
    ControlOutput out;
    const LaserScan before = world.scan(team[2]->T_world_robot, laser, 1.0);
    controller.step(input_for(2, team, &before, 1.0), &out);
    EXPECT_FALSE(out.diagnostics.scan.kept.points_robot_m.empty());
    for (auto& state : team) state->stamp_s = 2.0;  // a quarter turn takes 1 s at 1.5 rad/s
    team[2]->T_world_robot.heading_rad = -M_PI / 2.0;
    const LaserScan after = world.scan(team[2]->T_world_robot, laser, 2.0);
    controller.step(input_for(2, team, &after, 2.0), &out);
    EXPECT_TRUE(out.diagnostics.scan.kept.points_robot_m.empty());  // the laser no longer sees it
    EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    return out.diagnostics.free_turn_left_rad;
  };
  const double remembered_rad = free_turn_left_after_turning_away(3.0);
  EXPECT_GT(remembered_rad, deg_to_rad(2.0));
  EXPECT_LE(remembered_rad, deg_to_rad(4.7));
  EXPECT_EQ(free_turn_left_after_turning_away(0.0), std::numeric_limits<double>::infinity());
}

// The same wall, seen, then out of view once the robot has turned away, and the robot's
// localisation off by 3 cm in the second cycle (its noise): kept in the world frame, the
// remembered wall moves with that error; kept in the odometry frame, it stays where it
// was, so the free turn is the one without the error (narrow passage, seed 274: the free
// turn jumped by up to 26 degrees from cycle to cycle beside a wall behind the laser).
// A jump in the odometry frame faster than the robot can move (a reset), and a change of
// frame (odometry that starts, or stops being finite), forget what is remembered.
TEST(BrakingLimit, RemembersInTheOdometryFrameAndForgetsWhenItJumps) {
  const harness::LaserSpec laser = forward_laser();
  const FormationConfig config = triangle_config();
  enum class Odometry { kNone, kTrue, kJumps, kStarts, kGoesBad };
  const auto free_turn_left = [&](const Eigen::Vector2d& localisation_error_m, Odometry odometry) {
    auto team = team_at_rest(config, Pose2{}, 1.0);
    const harness::SegmentWorld world = wall_beside_left_front(team[2]->T_world_robot.translation_m);
    FormationController controller(config, 2);
    ControlOutput out;
    const LaserScan before = world.scan(team[2]->T_world_robot, laser, 1.0);
    ControlInput input = input_for(2, team, &before, 1.0);
    // The odometry frame here is the world frame: the true pose.
    if (odometry != Odometry::kNone && odometry != Odometry::kStarts) input.T_odom_robot = team[2]->T_world_robot;
    controller.step(input, &out);
    for (auto& state : team) state->stamp_s = 2.0;
    team[2]->T_world_robot.heading_rad = -M_PI / 2.0;
    const LaserScan after = world.scan(team[2]->T_world_robot, laser, 2.0);
    const Pose2 T_world_robot_true = team[2]->T_world_robot;
    team[2]->T_world_robot.translation_m += localisation_error_m;
    input = input_for(2, team, &after, 2.0);
    if (odometry == Odometry::kTrue || odometry == Odometry::kStarts) input.T_odom_robot = T_world_robot_true;
    if (odometry == Odometry::kJumps) input.T_odom_robot = Pose2{};  // reset to its origin, 1.5 m away
    if (odometry == Odometry::kGoesBad) input.T_odom_robot = Pose2{{std::nan(""), 0.0}, 0.0};
    controller.step(input, &out);
    EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    return out.diagnostics.free_turn_left_rad;
  };
  const Eigen::Vector2d none = Eigen::Vector2d::Zero();
  const Eigen::Vector2d error(0.03, 0.03);
  const double without_error_rad = free_turn_left(none, Odometry::kNone);
  ASSERT_LE(without_error_rad, deg_to_rad(4.7));
  EXPECT_NE(free_turn_left(error, Odometry::kNone), without_error_rad);
  EXPECT_EQ(free_turn_left(error, Odometry::kTrue), without_error_rad);
  EXPECT_EQ(free_turn_left(none, Odometry::kJumps), std::numeric_limits<double>::infinity());
  EXPECT_EQ(free_turn_left(none, Odometry::kStarts), std::numeric_limits<double>::infinity());
  EXPECT_EQ(free_turn_left(none, Odometry::kGoesBad), std::numeric_limits<double>::infinity());
}

// The same place, but what the laser saw there was a teammate, which the radio then puts
// far away: returns on a teammate's zone are not remembered, so nothing holds the turn.
TEST(BrakingLimit, ReturnsOnATeammateAreNotRemembered) {
  const harness::LaserSpec laser = forward_laser();
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  // The left follower's footprint (0.51 x 0.50) just beside the right one's left front,
  // its right edge 0.27 m to the right one's left.
  const Pose2& T_world_robot = team[2]->T_world_robot;
  team[1]->T_world_robot = Pose2{T_world_robot.transform_point({0.455, 0.52}), 0.0};
  const Eigen::Vector2d c = team[1]->T_world_robot.translation_m;
  const harness::SegmentWorld teammate_body({{{c.x() - 0.255, c.y() - 0.25}, {c.x() + 0.255, c.y() - 0.25}},
                                             {{c.x() - 0.255, c.y() - 0.25}, {c.x() - 0.255, c.y() + 0.25}}});
  FormationController controller(config, 2);
  ControlOutput out;
  const LaserScan before = teammate_body.scan(T_world_robot, laser, 1.0);
  controller.step(input_for(2, team, &before, 1.0), &out);
  ASSERT_FALSE(out.diagnostics.scan.kept.points_robot_m.empty());
  for (auto& state : team) state->stamp_s = 2.0;  // a quarter turn takes 1 s
  team[1]->T_world_robot.translation_m += Eigen::Vector2d(0.0, 3.0);  // gone, by the radio
  team[2]->T_world_robot.heading_rad = -M_PI / 2.0;
  const LaserScan after = empty_scan(2.0);
  controller.step(input_for(2, team, &after, 2.0), &out);
  ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  EXPECT_EQ(out.diagnostics.free_turn_left_rad, std::numeric_limits<double>::infinity());
}

// A lost scan leaves the robot with the one before: that scan's walls are placed by the
// way the robot has gone since (HeldScan), in its odometry frame or, without odometry, in
// the world frame. A follower 0.8 m short of a wall drives 0.3 m on while no new scan
// comes: its braking limit and its environment force see the wall 0.5 m off, as a new
// scan would show it, not still 0.8 m off (harsh levels, default experiment, seed 273,
// with the reverted push-only-across variant: five scans lost in a row, and the right
// follower met a wall at 0.7 m/s).
TEST(BrakingLimit, AHeldScanIsPlacedByTheWayTheRobotWentSince) {
  const FormationConfig config = triangle_config();
  const harness::LaserSpec laser = forward_laser();
  for (const bool odometry : {true, false}) {
    SCOPED_TRACE(odometry ? "odometry frame" : "world frame");
    auto team = team_at_rest(config, Pose2{}, 1.0);
    const Pose2 T_world_start = team[1]->T_world_robot;
    const double front = T_world_start.translation_m.x() + 0.255 + 0.8;
    const harness::SegmentWorld world({{{front, T_world_start.translation_m.y() - 0.6},
                                        {front, T_world_start.translation_m.y() + 0.6}}});
    const LaserScan held = world.scan(T_world_start, laser, 1.0);
    FormationController controller(config, 1);
    ControlOutput out;
    ControlInput input = input_for(1, team, &held, 1.0);
    if (odometry) input.T_odom_robot = Pose2{{10.0, -4.0}, 0.5};  // any fixed frame
    controller.step(input, &out);
    ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, 0.8, 0.02);

    for (auto& state : team) state->stamp_s = 1.1;
    team[1]->T_world_robot.translation_m.x() += 0.3;
    input = input_for(1, team, &held, 1.1);
    if (odometry) input.T_odom_robot = Pose2{{10.0, -4.0}, 0.5}.compose(Pose2{{0.3, 0.0}, 0.0});
    controller.step(input, &out);
    ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, 0.5, 0.02);

    // What a new scan from there shows: the same free distance and wall force.
    FormationController fresh_controller(config, 1);
    ControlOutput fresh;
    const LaserScan fresh_scan = world.scan(team[1]->T_world_robot, laser, 1.1);
    fresh_controller.step(input_for(1, team, &fresh_scan, 1.1), &fresh);
    EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, fresh.diagnostics.free_distance_ahead_m, 0.02);
    EXPECT_GT(fresh.diagnostics.environment_world_N.norm(), 1.0);
    EXPECT_NEAR((out.diagnostics.environment_world_N - fresh.diagnostics.environment_world_N).norm(), 0.0,
                0.05 * fresh.diagnostics.environment_world_N.norm());
  }
}

// The leader brakes for what its own scan shows: pulled by its planner at 20 N towards a
// wall 0.5 m ahead of its footprint, it never drives faster than stops it short of it.
TEST(BrakingLimit, TheLeaderBrakesForItsOwnScanToo) {
  const FormationConfig config = triangle_config();
  const double front = 0.255 + 0.5;
  const harness::SegmentWorld world({{{front, -1.0}, {front, 1.0}}});
  const double bound = stopping_speed_mps(config, 0.5 - 0.15);
  FormationController controller(config, 0);
  ControlOutput out;
  double fastest = 0.0;
  for (int k = 0; k < 30; ++k) {
    const double now = 1.0 + 0.1 * k;
    const auto team = team_at_rest(config, Pose2{}, now);
    const LaserScan scan = world.scan(Pose2{}, harness::LaserSpec{}, now);
    ControlInput input = input_for(0, team, &scan, now);
    input.attraction.force_world_N = {20.0, 0.0};
    controller.step(input, &out);
    ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
    fastest = std::max(fastest, out.command.linear_mps);
  }
  EXPECT_NEAR(out.diagnostics.free_distance_ahead_m, 0.5, 0.02);
  EXPECT_LE(fastest, bound + 1e-9);
  EXPECT_GT(fastest, 0.5 * bound);
}

TEST(FormationController, LeaderTotalIsAttractionPlusStructureOnly) {
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  team[2]->T_world_robot.translation_m += Eigen::Vector2d(-0.5, 0.0);  // a lagging follower
  FormationController controller(config, 0);
  ControlInput input = input_for(0, team, nullptr, 1.0);  // the leader needs no scan
  input.attraction.force_world_N = {20.0, 0.0};  // more than the saturated lagging link
  ControlOutput out;
  controller.step(input, &out);
  const ControlDiagnostics& d = out.diagnostics;
  ASSERT_EQ(d.safe_stop, SafeStopReason::kNone);
  EXPECT_TRUE(d.is_leader);
  EXPECT_LT(d.structure.total_world_N.x(), 0.0);  // the follower holds the leader back
  EXPECT_EQ(d.damping_world_N, Eigen::Vector2d::Zero());
  EXPECT_EQ(d.environment_world_N, Eigen::Vector2d::Zero());
  EXPECT_NEAR((d.total_world_N - (input.attraction.force_world_N + d.structure.total_world_N)).norm(), 0.0, 1e-9);
  EXPECT_GT(out.command.linear_mps, 0.0);
}

TEST(FormationController, TotalForceIsSaturated) {
  FormationConfig config = triangle_config();
  config.controller.max_total_force_N = 3.0;
  const auto team = team_at_rest(config, Pose2{}, 1.0);
  FormationController controller(config, 0);
  ControlInput input = input_for(0, team, nullptr, 1.0);
  input.attraction.force_world_N = {50.0, 0.0};
  ControlOutput out;
  controller.step(input, &out);
  EXPECT_TRUE(out.diagnostics.total_saturated);
  EXPECT_NEAR(out.diagnostics.total_world_N.norm(), 3.0, 1e-9);
}

// Drives the follower until it is moving, then makes `spoil` spoil the input, and checks
// that it brakes for `reason` down to a full stop, and resumes once the input is good.
void expect_brakes_and_recovers(StaleTeammatePolicy policy, SafeStopReason reason,
                                const std::function<void(ControlInput*)>& spoil) {
  FormationConfig config = triangle_config();
  config.controller.inputs.stale_teammate_policy = policy;
  FormationController controller(config, 1);
  ControlOutput out;
  double now = 0.0;
  auto team = team_at_rest(config, Pose2{}, now);
  team[0]->T_world_robot.translation_m.x() += 1.0;  // the leader ran ahead: the follower drives
  for (int k = 0; k < 20; ++k, now += 0.1) {
    for (auto& mate : team) mate->stamp_s = now;
    const LaserScan scan = empty_scan(now);
    controller.step(input_for(1, team, &scan, now), &out);
  }
  ASSERT_GT(out.command.linear_mps, 0.1);
  for (int k = 0; k < 40; ++k, now += 0.1) {
    for (auto& mate : team) mate->stamp_s = now;
    const LaserScan scan = empty_scan(now);
    ControlInput input = input_for(1, team, &scan, now);
    spoil(&input);
    const double before = controller.motion_generator().state().linear_mps;
    controller.step(input, &out);
    EXPECT_EQ(out.diagnostics.safe_stop, reason);
    EXPECT_LE(out.diagnostics.motion.state.linear_mps, before);  // never speeds up
  }
  EXPECT_EQ(out.command.linear_mps, 0.0);
  EXPECT_EQ(out.command.angular_radps, 0.0);
  for (auto& mate : team) mate->stamp_s = now;
  const LaserScan scan = empty_scan(now);
  controller.step(input_for(1, team, &scan, now), &out);
  EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  EXPECT_GT(out.diagnostics.total_world_N.x(), 0.0);
}

TEST(FormationControllerSafety, StaleTeammateBrakes) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kTeammateStale,
                             [](ControlInput* in) { in->team[2]->stamp_s -= 1.5; });
}

TEST(FormationControllerSafety, TeammateNeverHeardOfBrakes) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kTeammateStale,
                             [](ControlInput* in) { in->team[2].reset(); });
}

TEST(FormationControllerSafety, TeammateFromTheFutureCountsAsStale) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kTeammateStale,
                             [](ControlInput* in) { in->team[0]->stamp_s += 5.0; });
}

TEST(FormationControllerSafety, NonFiniteTeammateCountsAsStale) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kTeammateStale, [](ControlInput* in) {
    in->team[0]->T_world_robot.translation_m.x() = std::numeric_limits<double>::quiet_NaN();
  });
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kTeammateStale, [](ControlInput* in) {
    in->team[0]->position_sigma_m = std::numeric_limits<double>::infinity();
  });
}

TEST(FormationControllerSafety, AllLinksStaleUnderDropLinksBrakes) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kDropLinks, SafeStopReason::kNoFreshLink,
                             [](ControlInput* in) {
                               in->team[0]->stamp_s -= 2.0;
                               in->team[2]->stamp_s -= 2.0;
                             });
}

TEST(FormationControllerSafety, MissingScanBrakes) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kNoScan,
                             [](ControlInput* in) { in->scan = nullptr; });
}

TEST(FormationControllerSafety, StaleScanBrakes) {
  static LaserScan old_scan = empty_scan(-100.0);
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kScanStale,
                             [](ControlInput* in) { in->scan = &old_scan; });
}

// Fresh within scan_timeout_s (0.5 s) of now either way, the bound included; not a stamp
// older or from farther in the future, nor one that is not finite.
TEST(FormationControllerSafety, AScanIsFreshWithinTheTimeoutEitherWay) {
  InputCheckOptions options;
  options.scan_timeout_s = 0.5;
  const auto fresh_at = [&](double stamp_s) { return scan_is_fresh(empty_scan(stamp_s), 10.0, options); };
  EXPECT_TRUE(fresh_at(10.0));
  EXPECT_TRUE(fresh_at(9.5));
  EXPECT_TRUE(fresh_at(10.5));
  EXPECT_FALSE(fresh_at(9.49));
  EXPECT_FALSE(fresh_at(10.51));
  EXPECT_FALSE(fresh_at(std::nan("")));
  EXPECT_FALSE(fresh_at(-std::numeric_limits<double>::infinity()));
}

TEST(FormationControllerSafety, InvalidOwnStateBrakes) {
  expect_brakes_and_recovers(StaleTeammatePolicy::kBrake, SafeStopReason::kOwnStateInvalid, [](ControlInput* in) {
    in->own.T_world_robot.heading_rad = std::numeric_limits<double>::infinity();
  });
}

TEST(FormationControllerSafety, DropLinksKeepsGoingOnTheFreshLinks) {
  FormationConfig config = triangle_config();
  config.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kDropLinks;
  auto team = team_at_rest(config, Pose2{}, 3.0);
  team[0]->T_world_robot.translation_m.x() += 1.0;
  team[2]->stamp_s = 0.0;  // the other follower is stale
  const LaserScan scan = empty_scan(3.0);
  FormationController controller(config, 1);
  ControlOutput out;
  controller.step(input_for(1, team, &scan, 3.0), &out);
  EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  EXPECT_EQ(out.diagnostics.stale_teammates, std::vector<RobotIndex>{2});
  for (const LinkForce& link : out.diagnostics.structure.links) EXPECT_NE(link.other, 2u);
  EXPECT_GT(out.diagnostics.total_world_N.x(), 0.0);
}

TEST(FormationControllerSafety, StaleLeaderUnderDropLinksDropsTorsionalLinks) {
  FormationConfig config = triangle_config();
  config.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kDropLinks;
  auto team = team_at_rest(config, Pose2{}, 3.0);
  team[0]->stamp_s = 0.0;
  const LaserScan scan = empty_scan(3.0);
  FormationController controller(config, 1);
  ControlOutput out;
  controller.step(input_for(1, team, &scan, 3.0), &out);
  EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  for (const LinkForce& link : out.diagnostics.structure.links) {
    EXPECT_EQ(link.kind, LinkForce::Kind::kLinear);
    EXPECT_EQ(link.other, 2u);
  }
}

// A column a - b - c, each linked only to its neighbours; `c_torsion` adds a torsional
// link b - c, whose angle is measured from the leader's heading.
FormationConfig column_config(bool c_torsion) {
  return parse_formation_config(std::string(R"(
formation:
  robots: [a, b, c]
  leader: a
  shape: {a: [0, 0], b: [-1, 0], c: [-2, 0]}
  links:
    - {robots: [a, b]}
    - {robots: [b, c], kind: )") + (c_torsion ? "both" : "linear") + "}\n", "column.yaml");
}

TEST(FormationControllerSafety, StaleUnlinkedLeaderStopsOnlyFollowersThatNeedItsHeading) {
  for (const bool c_torsion : {false, true}) {
    const FormationConfig config = column_config(c_torsion);
    auto team = team_at_rest(config, Pose2{}, 3.0);
    team[0]->stamp_s = 0.0;  // the leader is stale; c is not linked to it
    const LaserScan scan = empty_scan(3.0);
    FormationController controller(config, 2);
    ControlOutput out;
    controller.step(input_for(2, team, &scan, 3.0), &out);
    EXPECT_EQ(out.diagnostics.safe_stop, c_torsion ? SafeStopReason::kTeammateStale : SafeStopReason::kNone)
        << "torsional link b-c: " << c_torsion;
  }
}

TEST(FormationControllerSafety, BrakingCycleReportsNoStaleScanData) {
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{}, 1.0);
  const harness::SegmentWorld world({{{-5.0, 1.5}, {5.0, 1.5}}});
  const LaserScan scan = world.scan(team[1]->T_world_robot, harness::LaserSpec{}, 1.0);
  FormationController controller(config, 1);
  ControlOutput out;
  controller.step(input_for(1, team, &scan, 1.0), &out);
  ASSERT_FALSE(out.diagnostics.scan.segments_robot.empty());
  controller.step(input_for(1, team, nullptr, 1.1), &out);
  EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNoScan);
  EXPECT_TRUE(out.diagnostics.scan.segments_robot.empty());
  EXPECT_TRUE(out.diagnostics.scan.kept.points_robot_m.empty());
}

TEST(FormationController, TeamOfTheWrongSizeIsAProgrammingError) {
  const FormationConfig config = triangle_config();
  FormationController controller(config, 1);
  ControlInput input;
  input.team.resize(2);
  ControlOutput out;
  EXPECT_THROW(controller.step(input, &out), std::invalid_argument);
}

TEST(FormationController, SameInputsGiveBitIdenticalCommands) {
  const FormationConfig config = triangle_config();
  auto team = team_at_rest(config, Pose2{{0.3, 0.1}, 0.2}, 0.0);
  team[0]->T_world_robot.translation_m.x() += 0.7;
  const harness::SegmentWorld world({{{-5.0, 1.3}, {5.0, 1.3}}});
  FormationController a(config, 1), b(config, 1);
  ControlOutput out_a, out_b;
  for (int k = 0; k < 50; ++k) {
    const double now = 0.1 * k;
    for (auto& mate : team) mate->stamp_s = now;
    const LaserScan scan = world.scan(team[1]->T_world_robot, harness::LaserSpec{}, now);
    a.step(input_for(1, team, &scan, now), &out_a);
    b.step(input_for(1, team, &scan, now), &out_b);
    EXPECT_EQ(out_a.command.linear_mps, out_b.command.linear_mps);
    EXPECT_EQ(out_a.command.angular_radps, out_b.command.angular_radps);
  }
}

// The force is taken in the frame the robot will have when the command acts: the base,
// still answering the previous command, turns on through the actuators' lag meanwhile. A
// leader turning at 1 rad/s with a fresh motion generator (previous command: rest) slows
// its turn at the acceleration limit alpha in 10 ms steps over the 0.15 s lag (the lag
// alone would slow it faster): 1 - 0.01 alpha k rad/s in step k = 1..15, so it turns
// 0.15 - 1e-4 alpha 120 rad (0.126 rad) before this command acts.
TEST(FormationController, TheForceIsTakenInTheFrameTheCommandActsIn) {
  const FormationConfig config = triangle_config();
  ASSERT_EQ(config.robot.actuator_time_constant_s, 0.15);
  ASSERT_EQ(config.robot.command_latency_s, 0.0);
  auto team = team_at_rest(config, Pose2{{1.0, 2.0}, 0.3}, 1.0);
  team[0]->angular_velocity_radps = 1.0;
  FormationController controller(config, 0);
  ControlInput input = input_for(0, team, nullptr, 1.0);
  input.attraction.force_world_N = Eigen::Vector2d(10.0, 0.0);
  ControlOutput out;
  controller.step(input, &out);
  ASSERT_EQ(out.diagnostics.safe_stop, SafeStopReason::kNone);
  const double turn_rad = 0.15 - 1e-4 * config.robot.limits.max_angular_accel_radps2 * 120.0;
  const Pose2 T_world_acting{team[0]->T_world_robot.translation_m, 0.3 + turn_rad};
  const Eigen::Vector2d expected_N = T_world_acting.rotate_to_child(out.diagnostics.total_world_N);
  EXPECT_NEAR(out.diagnostics.total_robot_N.x(), expected_N.x(), 1e-9);
  EXPECT_NEAR(out.diagnostics.total_robot_N.y(), expected_N.y(), 1e-9);
  EXPECT_LT(out.diagnostics.total_robot_N.y(), -1.0);  // the force lies right of where it will face
}

}  // namespace
}  // namespace formation
