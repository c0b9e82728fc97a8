// Fault injection and sweeps: each fault does what harness/README.md says and leads to the
// documented safe behaviour; a sweep's outcomes are those of single runs of the same seeds,
// whatever the number of threads.
#include <gtest/gtest.h>

#include "harness/run/experiment_runner.h"
#include "harness/run/sweep.h"
#include "harness/scenario/load_scenario.h"
#include "harness/sim/diff_drive_robot.h"
#include "harness/sim/fault_injector.h"
#include "harness/sim/radio.h"
#include "harness/sim/seeded_random.h"

namespace harness {
namespace {

const std::string kDefault = std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.scenario.yaml";

TEST(FaultInjector, DropsScansAndCorruptsReadingsAtTheirRates) {
  FaultModel model;
  model.scan_drop_probability = 0.3;
  model.spurious_reading_probability = 0.1;
  FaultInjector faults(model, 1, component_generator(1, 5));
  int dropped = 0, corrupted = 0, readings = 0;
  for (int k = 0; k < 2000; ++k) {
    dropped += faults.drop_scan() ? 1 : 0;
    formation::LaserScan scan;
    scan.ranges_m.assign(50, 4.0);
    faults.add_spurious_readings(&scan);
    for (const double r : scan.ranges_m) {
      EXPECT_LE(r, 4.0);
      EXPECT_GE(r, 0.0);
      corrupted += r < 4.0 ? 1 : 0;
      ++readings;
    }
  }
  EXPECT_NEAR(dropped / 2000.0, 0.3, 0.04);
  EXPECT_NEAR(static_cast<double>(corrupted) / readings, 0.1, 0.01);
}

TEST(FaultInjector, DriftIsARandomWalkOfItsRate) {
  FaultModel model;
  model.localisation_drift_m_per_sqrt_s = 0.05;
  // After 100 s the offset's deviation per axis is 0.05 * sqrt(100) = 0.5 m.
  double sum_sq = 0.0;
  const int robots = 400;
  FaultInjector faults(model, robots, component_generator(2, 5));
  formation::RobotState estimate;
  for (int robot = 0; robot < robots; ++robot) {
    for (int k = 0; k < 1000; ++k) {
      estimate.T_world_robot.translation_m.setZero();
      estimate.position_sigma_m = 0.01;  // the localiser's own noise, each cycle afresh
      faults.drift(robot, 0.1, &estimate);
    }
    sum_sq += estimate.T_world_robot.translation_m.x() * estimate.T_world_robot.translation_m.x();
    // The estimate says how far off it may be: its noise and the walk's deviation so far.
    EXPECT_NEAR(estimate.position_sigma_m, std::sqrt(0.01 * 0.01 + 0.5 * 0.5), 1e-9);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / robots), 0.5, 0.06);
}

TEST(Radio, SilentRobotNeitherSendsNorReceives) {
  Radio radio(3, RadioModel{0.0, 0.0}, component_generator(1, 3));
  formation::RobotState s;
  radio.set_silent(1, true);
  radio.broadcast(0, s, 0.0);
  radio.broadcast(1, s, 0.0);
  radio.deliver(0.0);
  EXPECT_TRUE(radio.received_by(2)[0].has_value());
  EXPECT_FALSE(radio.received_by(2)[1].has_value());  // 1 sent nothing
  EXPECT_FALSE(radio.received_by(1)[0].has_value());  // 1 heard nothing
  radio.set_silent(1, false);
  radio.broadcast(0, s, 1.0);
  radio.deliver(1.0);
  EXPECT_TRUE(radio.received_by(1)[0].has_value());
}

TEST(DiffDriveRobot, FailedMotorsIgnoreCommandsAndBrakeToRest) {
  DiffDriveRobot robot(formation::Pose2{}, formation::RobotModel{});
  robot.command({0.5, 0.0});
  for (int k = 0; k < 300; ++k) robot.step(0.01);
  ASSERT_GT(robot.velocity().linear_mps, 0.4);
  robot.fail_motors();
  robot.command({0.7, 1.0});
  for (int k = 0; k < 300; ++k) robot.step(0.01);
  EXPECT_LT(std::abs(robot.velocity().linear_mps), 1e-6);  // the lag decays exponentially
  EXPECT_LT(std::abs(robot.velocity().angular_radps), 1e-6);
}

// Seeds of the sweeps that once collided, run again as they were found. Three corridors,
// seed 802: braking towards the exit of corridor 2, the right follower kept its turn rate
// while it slowed, turned ever tighter, and touched the corridor's wall at 78.45 s. The
// braking limit now follows the arc of the slowed command too.
TEST(SweptSeeds, ThreeCorridorsSeed802StaysOffTheWall) {
  Scenario scenario = load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/three_corridors/three_corridors.scenario.yaml");
  scenario.seed = 802;
  scenario.duration_s = 85.0;  // past the touch
  const RunResult r = run_scenario(scenario);
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
  // The run got past the moment it guards: it was still going at 78.45 s, or had arrived.
  EXPECT_TRUE(r.goal_reached || r.sim_time_s > 78.45) << formation::to_string(r.leader_status) << " at " << r.sim_time_s;
}

// Timing faults: a command takes effect as late as the delay says; a robot whose every
// cycle is missed never gets a command; scans held back leave the run as deterministic.
TEST(Faults, ACommandDelayMakesTheTeamMoveOffThatMuchLater) {
  Scenario scenario = load_scenario(kDefault);
  scenario.duration_s = 3.0;
  const auto first_motion_s = [](const RunResult& r) {
    for (const TrajectorySample& s : r.trajectory) {
      if (std::abs(s.actual.linear_mps) > 1e-6 || std::abs(s.actual.angular_radps) > 1e-6) return s.time_s;
    }
    return -1.0;
  };
  const double on_time_s = first_motion_s(run_scenario(scenario));
  scenario.faults.timing.delay_s = 0.5;
  const RunResult late = run_scenario(scenario);
  ASSERT_GE(on_time_s, 0.0);
  EXPECT_NEAR(first_motion_s(late), on_time_s + 0.5, 1e-9);

  scenario.faults.timing = TimingFaults{};
  scenario.faults.timing.missed_cycle_probability = 1.0;
  EXPECT_LT(first_motion_s(run_scenario(scenario)), 0.0);  // never commanded, never moves

  scenario.faults.timing = TimingFaults{0.05, 0.1, 0.1, 0.3};
  const RunResult a = run_scenario(scenario), b = run_scenario(scenario);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].pose.translation_m, b.trajectory[i].pose.translation_m) << i;
  }
}

TEST(Faults, ALeaderThatStopsDeadStopsTheTeamWithoutACollision) {
  Scenario scenario = load_scenario(kDefault);
  scenario.faults.robot_failure = RobotFailure{RobotFailure::Kind::kMotorFailure, "leader", 5.0};
  // Long enough for the stuck rule to fire after the failure.
  scenario.duration_s = 5.0 + scenario.formation.planner.stuck_time_s + 10.0;
  const RunResult r = run_scenario(scenario);
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
  EXPECT_FALSE(r.goal_reached);
  // Its planner notices it makes no progress and says so: a graceful stop.
  EXPECT_EQ(r.outcome, RunOutcome::kGracefulStop);
  EXPECT_EQ(r.leader_status, formation::AttractionStatus::kStuck);
  // Everybody ends at rest near where the leader stopped.
  const std::size_t n = 3;
  for (std::size_t k = 0; k < n; ++k) EXPECT_LT(std::abs(r.trajectory[r.trajectory.size() - n + k].actual.linear_mps), 0.06);
}

TEST(Faults, ABlackedOutFollowerBrakesThenRejoins) {
  Scenario scenario = load_scenario(kDefault);
  scenario.faults.radio_blackout = RadioBlackout{"right", 10.0, 3.0};
  const RunResult r = run_scenario(scenario);
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
  EXPECT_TRUE(r.goal_reached);  // it rejoined
  // 'right' hears nobody from 10 s: after the 1 s teammate timeout it brakes to rest.
  double slowest = 1.0, fastest_after = 0.0;
  for (const TrajectorySample& s : r.trajectory) {
    if (s.robot != 2) continue;
    if (s.time_s > 12.0 && s.time_s < 13.0) slowest = std::min(slowest, std::abs(s.commanded.linear_mps));
    if (s.time_s > 14.0 && s.time_s < 20.0) fastest_after = std::max(fastest_after, s.commanded.linear_mps);
  }
  EXPECT_EQ(slowest, 0.0);
  EXPECT_GT(fastest_after, 0.2);
}

TEST(Faults, LostScansAndSpuriousReadingsAreSurvived) {
  Scenario scenario = load_scenario(kDefault);
  scenario.faults.scan_drop_probability = 0.2;
  scenario.faults.spurious_reading_probability = 0.01;
  scenario.duration_s = 20.0;
  const RunResult r = run_scenario(scenario);
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
  EXPECT_GT(r.robots[0].path_length_m, 4.0);  // the team still moves
}

TEST(Sweep, OutcomesAreThoseOfSingleRunsWhateverTheThreads) {
  Scenario scenario = load_scenario(kDefault);
  scenario.duration_s = 20.0;
  const SweepResult one = run_sweep(scenario, 5, 4, 1);
  const SweepResult two = run_sweep(scenario, 5, 4, 2);
  ASSERT_EQ(one.runs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.runs[i].seed, 5 + i);
    EXPECT_EQ(one.runs[i].outcome, two.runs[i].outcome);
    EXPECT_EQ(one.runs[i].min_clearance_m, two.runs[i].min_clearance_m);  // bit for bit
    Scenario single = scenario;
    single.seed = 5 + i;
    EXPECT_EQ(run_scenario(single).min_clearance_m, one.runs[i].min_clearance_m);
  }
  EXPECT_EQ(one.successes + one.graceful_stops + one.timeouts + one.collisions, 4u);
}

}  // namespace
}  // namespace harness
