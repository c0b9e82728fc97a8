// The Player driver's seam: cfg options into typed options (units, degrees, defaults,
// refusals naming the option and value), and Player's data into control cycles (goal,
// idle pass-through, the scan as used, safe stops on stale input, laser and teammates,
// and recovery).
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formation/config/config_error.h"
#include "formation/driver/driver_core.h"
#include "formation/driver/driver_options.h"

namespace formation::driver {
namespace {

const std::string kSource = FORMATION_SOURCE_DIR;

// A driver block as tests write it: option -> values.
class FakeCfg : public CfgSource {
 public:
  explicit FakeCfg(std::map<std::string, std::vector<std::string>> options) : options_(std::move(options)) {}
  int value_count(const std::string& name) const override {
    const auto it = options_.find(name);
    return it == options_.end() ? 0 : static_cast<int>(it->second.size());
  }
  std::string value(const std::string& name, int index) const override { return options_.at(name).at(index); }
  std::string where() const override { return "test.cfg"; }
  std::string file_value(const std::string& name) const override {
    const std::string& v = options_.at(name).at(0);
    return v.front() == '/' ? v : kSource + "/maps/demo/" + v;
  }
  std::map<std::string, std::vector<std::string>> options_;
};

FakeCfg block(const std::string& robot, std::map<std::string, std::vector<std::string>> extra = {}) {
  std::map<std::string, std::vector<std::string>> options{{"config", {"../../plugin/config/triangle.yaml"}},
                                                          {"robot", {robot}}};
  for (auto& [k, v] : extra) options[k] = v;
  return FakeCfg(options);
}

std::string refusal(const FakeCfg& cfg) {
  try {
    parse_driver_options(cfg);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST(DriverOptions, DefaultsComeFromTheFormationConfig) {
  const DriverOptions options = parse_driver_options(block("left"));
  EXPECT_EQ(options.robot_name, "left");
  EXPECT_EQ(options.self, 1u);
  EXPECT_FALSE(options.is_leader);
  EXPECT_EQ(options.formation.gains.spring_stiffness_N_per_m, 30.0);
  EXPECT_FALSE(options.leader_map);
  EXPECT_FALSE(options.initial_goal);
  EXPECT_TRUE(options.odometry_from_output);
  EXPECT_FALSE(parse_driver_options(block("left", {{"odometry", {"none"}}})).odometry_from_output);
}

TEST(DriverOptions, OverridesConvertDegreesAndKeepMetres) {
  const DriverOptions options = parse_driver_options(block(
      "leader", {{"role", {"leader"}},
                 {"gains", {"10", "5", "2", "1"}},
                 {"max_speed", {"0.4", "90"}},
                 {"max_accel", {"0.3", "45"}},
                 {"deadband", {"0.1", "3"}},
                 {"security_distance", {"1.2"}},
                 {"goal_tol", {"0.4"}},
                 {"control_period", {"0.3"}},
                 {"stale_timeout", {"2"}},
                 {"command_latency", {"0.25"}},
                 {"safe_behaviour", {"drop_links"}},
                 {"map", {"narrowing_corridor.yaml"}},
                 {"goal", {"25", "0", "90"}}}));
  const FormationConfig& f = options.formation;
  EXPECT_TRUE(options.is_leader);
  EXPECT_EQ(f.gains.spring_stiffness_N_per_m, 10.0);
  EXPECT_EQ(f.gains.body_damping_Ns_per_m, 1.0);
  EXPECT_EQ(f.robot.limits.max_forward_mps, 0.4);
  EXPECT_NEAR(f.robot.limits.max_angular_radps, M_PI / 2.0, 1e-15);
  EXPECT_NEAR(f.robot.limits.max_angular_accel_radps2, M_PI / 4.0, 1e-15);
  EXPECT_NEAR(f.robot.limits.deadband_angular_radps, 3.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(f.scan.security_distance_m, 1.2);
  EXPECT_EQ(f.planner.goal_tolerance_m, 0.4);
  EXPECT_EQ(f.controller.control_period_s, 0.3);
  EXPECT_EQ(f.controller.inputs.teammate_timeout_s, 2.0);
  EXPECT_EQ(f.robot.command_latency_s, 0.25);
  EXPECT_EQ(f.controller.inputs.stale_teammate_policy, StaleTeammatePolicy::kDropLinks);
  ASSERT_TRUE(options.leader_map);
  ASSERT_TRUE(options.initial_goal);
  EXPECT_EQ(options.initial_goal->position_world_m, Eigen::Vector2d(25.0, 0.0));
  EXPECT_NEAR(options.initial_goal->heading_rad, M_PI / 2.0, 1e-15);
}

TEST(DriverOptions, BadBlocksAreRefusedNamingOptionAndValue) {
  const auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  std::string m = refusal(block("left", {{"role", {"captain"}}}));
  EXPECT_TRUE(has(m, "role") && has(m, "captain")) << m;
  m = refusal(block("left", {{"role", {"leader"}}}));
  EXPECT_TRUE(has(m, "role") && has(m, "contradicts")) << m;
  m = refusal(block("middle"));
  EXPECT_TRUE(has(m, "robot") && has(m, "middle") && has(m, "leader, left, right")) << m;
  m = refusal(block("left", {{"gains", {"30", "-1", "20", "2"}}}));
  EXPECT_TRUE(has(m, "gains") && has(m, "kv") && has(m, "-1")) << m;
  m = refusal(block("left", {{"gains", {"30", "26"}}}));
  EXPECT_TRUE(has(m, "gains") && has(m, "needs 4 values, got 2")) << m;
  m = refusal(block("left", {{"max_speed", {"fast", "90"}}}));
  EXPECT_TRUE(has(m, "max_speed") && has(m, "'fast'")) << m;
  m = refusal(block("left", {{"control_period", {"0"}}}));
  EXPECT_TRUE(has(m, "control_period") && has(m, "> 0")) << m;
  m = refusal(block("left", {{"safe_behaviour", {"panic"}}}));
  EXPECT_TRUE(has(m, "safe_behaviour") && has(m, "panic")) << m;
  m = refusal(block("left", {{"goal", {"1", "2", "0"}}}));
  EXPECT_TRUE(has(m, "goal") && has(m, "follower")) << m;
  m = refusal(FakeCfg(std::map<std::string, std::vector<std::string>>{{"robot", {"left"}}}));
  EXPECT_TRUE(has(m, "config") && has(m, "required")) << m;
  m = refusal(block("left", {{"odometry", {"wheels"}}}));
  EXPECT_TRUE(has(m, "odometry") && has(m, "'wheels'") && has(m, "output or none")) << m;
  m = refusal(block("leader", {{"map", {"missing.yaml"}}}));
  EXPECT_TRUE(has(m, "missing.yaml")) << m;
}

// A straight corridor 2 m wide along x, as a 181-beam scan from the robot at the origin
// heading 0: walls at y = +-1.
PlayerLaserScan corridor_scan() {
  PlayerLaserScan scan;
  scan.min_angle_rad = -M_PI / 2.0;
  scan.resolution_rad = M_PI / 180.0;
  scan.max_range_m = 8.0;
  for (int k = 0; k < 181; ++k) {
    const double a = scan.min_angle_rad + k * scan.resolution_rad;
    const double s = std::abs(std::sin(a));
    scan.ranges_m.push_back(s < 1e-9 ? 8.0 : std::min(8.0, 1.0 / s));
  }
  return scan;
}

TEST(DriverCore, LeaderIsIdleUntilAGoalThenDrivesToIt) {
  DriverCore core(parse_driver_options(block("leader")));
  core.on_own_state(0.0, {0.0, 0.0, 0.0}, {});
  core.on_scan(0.0, corridor_scan(), Pose2{});
  EXPECT_FALSE(core.cycle(0.0).active);  // idle: CMD_VEL passes through
  core.set_goal({{5.0, 0.0}, 0.0});
  double v = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.1 * k;
    core.on_own_state(t, {0.0, 0.0, 0.0}, {v, 0.0, 0.0});
    core.on_scan(t, corridor_scan(), Pose2{});
    core.on_teammate_state(1, t, {-1.2, 0.9, 0.0}, {});
    core.on_teammate_state(2, t, {-1.2, -0.9, 0.0}, {});
    const DriverCycle cycle = core.cycle(t);
    ASSERT_TRUE(cycle.active);
    EXPECT_EQ(cycle.safe_stop, SafeStopReason::kNone);
    v = cycle.command.px;
  }
  EXPECT_GT(v, 0.05);  // forward, towards the goal along +x
}

// The driver's cycle follows its laser: each new scan, spaced by at least three quarters
// of a control period, makes a cycle due; the clock makes one only after 1.5 periods
// without a scan. Its timing says how the cycles went.
TEST(DriverCore, CyclesArePacedByTheLaserAndByTheClockOnlyWhileItIsSilent) {
  DriverCore core(parse_driver_options(block("leader")));
  const auto scan_at = [&](double t) { core.on_scan(t, corridor_scan(), Pose2{}); };
  EXPECT_TRUE(core.cycle_due(0.0));  // the first cycle runs at once
  scan_at(0.0);
  core.cycle(0.0);
  EXPECT_FALSE(core.cycle_due(0.1));   // no new scan yet
  EXPECT_FALSE(core.cycle_due(0.149));
  scan_at(0.1);
  EXPECT_TRUE(core.cycle_due(0.1));    // the next scan, a period on
  core.cycle(0.1);
  scan_at(0.16);                       // a scan too soon after the last cycle's
  EXPECT_FALSE(core.cycle_due(0.16));
  EXPECT_TRUE(core.cycle_due(0.25));   // the laser silent for 1.5 periods: the clock
  core.cycle(0.25);
  const DriverTiming timing = core.take_timing();
  EXPECT_EQ(timing.cycles, 3u);
  EXPECT_EQ(timing.without_new_scan, 0u);  // the third cycle took the 0.16 s scan
  EXPECT_NEAR(timing.max_period_s, 0.15, 1e-9);
  EXPECT_NEAR(timing.mean_period_s, 0.125, 1e-9);
  EXPECT_NEAR(timing.max_scan_age_s, 0.09, 1e-9);
  EXPECT_GT(timing.max_compute_s, 0.0);
  EXPECT_EQ(core.take_timing().cycles, 0u);  // taken: the count starts again
  core.cycle(0.4);  // no scan since: counted as a cycle without one
  EXPECT_EQ(core.take_timing().without_new_scan, 1u);

  // A 300 ms control period under a 10 Hz laser: every third scan.
  DriverOptions slow = parse_driver_options(block("leader"));
  slow.formation.controller.control_period_s = 0.3;
  DriverCore paced(slow);
  paced.on_scan(0.0, corridor_scan(), Pose2{});
  paced.cycle(0.0);
  int cycles = 0;
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.1 * k;
    paced.on_scan(t, corridor_scan(), Pose2{});
    if (paced.cycle_due(t)) {
      paced.cycle(t);
      ++cycles;
    }
  }
  EXPECT_EQ(cycles, 10);
}

// The planning leader's laser goes quiet: once its last scan is older than scan_timeout
// (0.5 s) the planner gets none and asks to stop, and the leader brakes; it drives on when
// scans come again.
TEST(DriverCore, PlanningLeaderStopsWhileItsLaserIsQuietAndResumes) {
  DriverCore core(parse_driver_options(block("leader", {{"map", {"narrowing_corridor.yaml"}}})));
  core.set_goal({{5.0, 0.0}, 0.0});
  const auto feed = [&](double t, bool laser) {
    core.on_own_state(t, {0.0, 0.0, 0.0}, {});
    if (laser) core.on_scan(t, corridor_scan(), Pose2{});
    core.on_teammate_state(1, t, {-1.2, 0.9, 0.0}, {});
    core.on_teammate_state(2, t, {-1.2, -0.9, 0.0}, {});
    return core.cycle(t);
  };
  DriverCycle c;
  for (int k = 0; k < 5; ++k) c = feed(0.1 * k, true);
  EXPECT_EQ(c.status, AttractionStatus::kDriving);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kNone);
  c = feed(0.8, false);  // 0.4 s since the last scan: still fresh
  EXPECT_EQ(c.status, AttractionStatus::kDriving);
  c = feed(1.0, false);  // 0.6 s
  EXPECT_EQ(c.status, AttractionStatus::kNoScan);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kPlannerStop);
  c = feed(1.1, true);
  EXPECT_EQ(c.status, AttractionStatus::kDriving);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kNone);
}

// An idle follower says what it waits for: its own state first, then a teammate's; once it
// has both it drives and waits for nothing. An idle leader waits for a goal, which is no
// input.
TEST(DriverCore, AnIdleFollowerSaysWhatItWaitsFor) {
  DriverCore left(parse_driver_options(block("left")));
  DriverCycle c = left.cycle(0.0);
  EXPECT_FALSE(c.active);
  EXPECT_EQ(c.waiting_for, "its own state");
  left.on_own_state(0.1, {-1.2, 0.9, 0.0}, {0.0, 0.0, 0.0});
  c = left.cycle(0.1);
  EXPECT_FALSE(c.active);
  EXPECT_EQ(c.waiting_for, "a teammate's state");
  left.on_teammate_state(0, 0.2, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  left.on_scan(0.2, corridor_scan(), Pose2{{0.16, 0.0}, 0.0});
  c = left.cycle(0.2);
  EXPECT_TRUE(c.active);
  EXPECT_EQ(c.waiting_for, "");
  DriverCore leader(parse_driver_options(block("leader")));
  EXPECT_EQ(leader.cycle(0.0).waiting_for, "");
}

TEST(DriverCore, FollowerBrakesOnStaleInputLaserOrTeammatesAndRecovers) {
  DriverCore core(parse_driver_options(block("left")));
  const auto feed = [&](double t, bool own, bool laser, bool team) {
    if (own) core.on_own_state(t, {-1.2, 0.9, 0.0}, {0.2, 0.0, 0.0});
    if (laser) core.on_scan(t, corridor_scan(), Pose2{{0.16, 0.0}, 0.0});
    if (team) {
      core.on_teammate_state(0, t, {0.5, 0.0, 0.0}, {0.2, 0.0, 0.0});
      core.on_teammate_state(2, t, {-1.2, -0.9, 0.0}, {0.2, 0.0, 0.0});
    }
    return core.cycle(t);
  };
  EXPECT_FALSE(core.cycle(0.0).active);  // knows nothing yet
  DriverCycle c;
  for (int k = 0; k < 5; ++k) c = feed(0.1 * k, true, true, true);
  EXPECT_TRUE(c.active);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kNone);
  // The laser goes quiet: after scan_timeout (0.5 s) the follower brakes.
  for (int k = 5; k < 15; ++k) c = feed(0.1 * k, true, false, true);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kScanStale);
  c = feed(1.5, true, true, true);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kNone);
  // The teammates go quiet for longer than stale_timeout (1 s).
  for (int k = 16; k < 30; ++k) c = feed(0.1 * k, true, true, false);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kTeammateStale);
  c = feed(3.0, true, true, true);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kNone);
  // The input device stalls.
  for (int k = 31; k < 45; ++k) c = feed(0.1 * k, false, true, true);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kOwnStateInvalid);
  c = feed(4.5, true, true, true);
  EXPECT_EQ(c.safe_stop, SafeStopReason::kNone);
}

// The output device's pose is the robot's odometry: the braking limit's memory is kept in
// its frame while it comes in, in the world frame once it has gone quiet for longer than
// stale_timeout (1 s), and never with `odometry none`.
TEST(DriverCore, TheMemoryUsesTheOutputDevicesOdometryWhileItIsFresh) {
  const auto memory_frames = [](const FakeCfg& cfg) {
    DriverCore core(parse_driver_options(cfg));
    std::vector<bool> in_odometry;
    for (int k = 0; k < 30; ++k) {
      const double t = 0.1 * k;
      core.on_own_state(t, {-1.2, 0.9, 0.0}, {});
      if (k < 10) core.on_odometry(t, {3.0, -4.0, 0.5});  // its own frame: anywhere
      core.on_scan(t, corridor_scan(), Pose2{{0.16, 0.0}, 0.0});
      core.on_teammate_state(0, t, {0.0, 0.0, 0.0}, {});
      core.on_teammate_state(2, t, {-1.2, -0.9, 0.0}, {});
      const DriverCycle cycle = core.cycle(t);
      EXPECT_EQ(cycle.safe_stop, SafeStopReason::kNone);
      in_odometry.push_back(core.diagnostics().memory_in_odometry_frame);
    }
    return in_odometry;
  };
  const std::vector<bool> with = memory_frames(block("left"));
  EXPECT_TRUE(with[0] && with[9] && with[18]);  // at 1.8 s the last pose, 0.9 s old, is fresh
  EXPECT_FALSE(with[20] || with[29]);          // from 2.0 s, older than 1 s
  const std::vector<bool> without = memory_frames(block("left", {{"odometry", {"none"}}}));
  EXPECT_FALSE(without[0] || without[9]);
}

// A scan that arrives after the odometry has moved on was taken from where the robot was
// at its stamp: between odometry stamped 0.0 s (heading 0) and 0.3 s (heading 0.5 rad),
// the robot reporting a steady turn of 5/3 rad/s, a scan stamped 0.1 s is placed from
// heading 1/6 rad, so the corridor's walls (1 m off on
// either side when it was taken) lie 1 m off along the normal turned by 1/3 rad in the
// robot's frame now. The cycles run 50 ms after the odometry: its stamps are the ones that
// count.
TEST(DriverCore, ALateScanIsPlacedAtTheOdometrysPoseOfItsStamp) {
  DriverCore core(parse_driver_options(block("left")));
  const auto feed_states = [&](double t, double heading_rad) {
    core.on_own_state(t, {0.0, 0.0, heading_rad}, {0.0, 0.0, 0.5 / 0.3});
    core.on_odometry(t, {0.0, 0.0, heading_rad});
    core.on_teammate_state(0, t, {1.2, -0.9, 0.0}, {});
    core.on_teammate_state(2, t, {0.0, -1.8, 0.0}, {});
  };
  feed_states(0.0, 0.0);
  core.on_scan(0.0, corridor_scan(), Pose2{});
  ASSERT_EQ(core.cycle(0.05).safe_stop, SafeStopReason::kNone);
  feed_states(0.3, 0.5);
  core.on_scan(0.1, corridor_scan(), Pose2{});
  ASSERT_EQ(core.cycle(0.35).safe_stop, SafeStopReason::kNone);
  const std::vector<Eigen::Vector2d>& kept = core.diagnostics().scan.kept.points_robot_m;
  ASSERT_GT(kept.size(), 20u);
  const double turned_rad = 0.5 - 0.5 / 3.0;
  const Eigen::Vector2d normal(std::sin(turned_rad), std::cos(turned_rad));
  for (const Eigen::Vector2d& q : kept) EXPECT_NEAR(std::abs(q.dot(normal)), 1.0, 1e-9) << q.transpose();
}

TEST(DriverCore, UsedScanKeepsOnlyTheReturnsTheStackUsed) {
  DriverCore core(parse_driver_options(block("left")));
  core.on_own_state(0.0, {0.0, 0.0, 0.0}, {});
  PlayerLaserScan scan = corridor_scan();
  scan.ranges_m[90] = 0.5;  // a lone return straight ahead: an outlier
  core.on_scan(0.0, scan, Pose2{});
  core.on_teammate_state(0, 0.0, {1.2, -0.9, 0.0}, {});
  core.on_teammate_state(2, 0.0, {0.0, -1.8, 0.0}, {});
  const DriverCycle cycle = core.cycle(0.0);
  ASSERT_EQ(cycle.safe_stop, SafeStopReason::kNone);
  ASSERT_TRUE(cycle.used_scan);
  const PlayerLaserScan& used = *cycle.used_scan;
  ASSERT_EQ(used.ranges_m.size(), scan.ranges_m.size());
  EXPECT_EQ(used.ranges_m[90], 8.0);  // filtered out: no echo
  EXPECT_EQ(used.ranges_m[0], 1.0);   // the wall beside the robot, kept
  EXPECT_EQ(used.ranges_m[50], 8.0);  // a wall return 1.56 m away, beyond the security distance: unused
  EXPECT_EQ(used.ranges_m[20], scan.ranges_m[20]);  // 1.06 m away: used
}

}  // namespace
}  // namespace formation::driver
