// The observation checks on recordings built by hand, whose answers are known in closed form.
#include "harness/observe/observe_run.h"

#include <cmath>

#include <gtest/gtest.h>

#include "formation/config/load_formation_config.h"

namespace harness {
namespace {

const Observation& find(const std::vector<Observation>& all, const std::string& id) {
  for (const Observation& o : all) {
    if (o.id == id) return o;
  }
  throw std::runtime_error("no observation " + id);
}

double figure(const Observation& o, const std::string& name) {
  for (const Figure& f : o.figures) {
    if (f.name == name) return f.value;
  }
  throw std::runtime_error("no figure " + name + " in " + o.id);
}

Zone box(const std::string& name, double x0, double y0, double x1, double y1) {
  return {name, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// The triangle (leader, left, right; smallest rest link 1.5 m), a 0.1 s cycle, and a
// recording the tests fill in: each cycle, each robot's pose and velocities.
class Observations : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_.formation = formation::load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
    scenario_.observations = ObservationSpec{};
    result_.verified = true;
    result_.collision_free = true;
    result_.min_clearance_m = 0.4;
  }
  // Appends one cycle: the robots at `x` [m] (and y), all at speed v and turn rate w.
  void cycle(double time_s, const std::vector<Eigen::Vector2d>& positions, double formation_error_m,
             const std::vector<double>& v = {}, const std::vector<double>& w = {}) {
    for (std::size_t k = 0; k < positions.size(); ++k) {
      TrajectorySample s;
      s.time_s = time_s;
      s.robot = k;
      s.pose = {positions[k], 0.0};
      s.actual = {v.empty() ? 0.0 : v[k], w.empty() ? 0.0 : w[k]};
      s.commanded = s.actual;
      result_.trajectory.push_back(s);
    }
    result_.cycles.push_back({time_s, formation_error_m});
    result_.sim_time_s = time_s;
  }
  std::vector<Observation> observe() { return observe_run(scenario_, result_); }

  Scenario scenario_;
  RunResult result_;
};

TEST(ZoneTest, ContainsFollowsTheEvenOddRule) {
  const Zone square = box("square", 0.0, 0.0, 2.0, 1.0);
  EXPECT_TRUE(square.contains({1.0, 0.5}));
  EXPECT_FALSE(square.contains({2.5, 0.5}));
  EXPECT_FALSE(square.contains({1.0, -0.1}));
  // A concave L: the notch is outside.
  const Zone ell{"ell", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  EXPECT_TRUE(ell.contains({0.5, 1.5}));
  EXPECT_FALSE(ell.contains({1.5, 1.5}));
}

TEST_F(Observations, NoSpecMeansNoObservations) {
  scenario_.observations.reset();
  cycle(0.0, {{0, 0}, {-1, 1}, {-1, -1}}, 0.0);
  EXPECT_TRUE(observe().empty());
  EXPECT_FALSE(all_hold({}));
}

TEST_F(Observations, AlwaysOnChecksFollowTheVerdictAndTheBudget) {
  cycle(0.0, {{0, 0}, {-1, 1}, {-1, -1}}, 0.0);
  result_.goal_reached = true;
  result_.time_to_goal_s = 12.0;
  result_.max_control_cycle_compute_s = 0.31;
  std::vector<Observation> all = observe();
  EXPECT_TRUE(find(all, "collision_free").holds);
  EXPECT_TRUE(find(all, "goal_reached").holds);
  EXPECT_FALSE(find(all, "control_cycle_within_budget").holds);  // 310 ms > 300 ms
  EXPECT_DOUBLE_EQ(figure(find(all, "control_cycle_within_budget"), "max_control_cycle_compute"), 310.0);
  result_.collision_free = false;
  EXPECT_FALSE(find(observe(), "collision_free").holds);
  EXPECT_FALSE(all_hold(observe()));
}

TEST_F(Observations, DeformationInsideAndRecoveryAfterAreMeasuredAgainstTheRestSpacing) {
  scenario_.observations->narrow_zones.push_back(box("gap", 10.0, -1.0, 12.0, 1.0));
  // Tolerance: 10 % of 1.5 m = 0.15 m. Outside, inside (error 0.6 m), then out with the
  // error falling below 0.15 m at t = 4 and staying there.
  const std::vector<double> errors{0.0, 0.1, 0.6, 0.6, 0.3, 0.2, 0.14, 0.12, 0.1};
  for (std::size_t c = 0; c < errors.size(); ++c) {
    const double x = (c == 2 || c == 3) ? 11.0 : (c < 2 ? 5.0 : 20.0);
    cycle(0.5 * c, {{x, 0}, {x - 30, 5}, {x - 30, -5}}, errors[c]);
  }
  const std::vector<Observation> all = observe();
  const Observation& deformed = find(all, "deformed_in:gap");
  EXPECT_TRUE(deformed.holds);
  EXPECT_DOUBLE_EQ(figure(deformed, "cycles_inside"), 2.0);
  EXPECT_DOUBLE_EQ(figure(deformed, "max_formation_error_of_rest_spacing"), 40.0);
  const Observation& recovers = find(all, "recovers_shape");
  EXPECT_TRUE(recovers.holds);
  EXPECT_DOUBLE_EQ(figure(recovers, "left_last_place_at"), 1.5);
  EXPECT_DOUBLE_EQ(figure(recovers, "recovery_time_after_leaving"), 3.0 - 1.5);
}

TEST_F(Observations, ShapeNotTakenBackOrNoDeformationIsNotReproduced) {
  scenario_.observations->narrow_zones.push_back(box("gap", 10.0, -1.0, 12.0, 1.0));
  cycle(0.0, {{11, 0}, {-30, 5}, {-30, -5}}, 0.1);  // inside, hardly deformed
  cycle(0.5, {{20, 0}, {-30, 5}, {-30, -5}}, 0.1);
  cycle(1.0, {{20, 0}, {-30, 5}, {-30, -5}}, 0.2);  // the last error is above the tolerance
  const std::vector<Observation> all = observe();
  EXPECT_FALSE(find(all, "deformed_in:gap").holds);
  EXPECT_FALSE(find(all, "recovers_shape").holds);
}

TEST_F(Observations, TurnReversalsCountSignChangesOutsideTheDeadBand) {
  scenario_.observations->max_turn_reversals_per_min = 2.0;
  // One minute; the leader's turn rate goes +, (inside the dead band), -, +: two reversals;
  // the followers never turn.
  const std::vector<double> w{0.3, 0.01, -0.01, -0.3, 0.3};
  for (std::size_t c = 0; c < w.size(); ++c) cycle(15.0 * c, {{0, 0}, {-1, 1}, {-1, -1}}, 0.0, {}, {w[c], 0.0, 0.0});
  Observation smooth = find(observe(), "smooth_motion");
  EXPECT_DOUBLE_EQ(figure(smooth, "max_turn_reversals_per_min"), 2.0);
  EXPECT_TRUE(smooth.holds);
  scenario_.observations->max_turn_reversals_per_min = 1.5;
  EXPECT_FALSE(find(observe(), "smooth_motion").holds);
}

TEST_F(Observations, FollowersStillAtTheStartWhileTheirForcesGrow) {
  scenario_.observations->min_still_cycles_at_start = 3;
  for (std::size_t c = 0; c < 6; ++c) {
    const double v = c < 4 ? 0.0 : 0.2;  // still for 4 cycles, then off
    cycle(0.3 * c, {{0, 0}, {-1, 1}, {-1, -1}}, 0.0, {0.3, v, v});
    for (std::size_t k = 1; k < 3; ++k) result_.trajectory[3 * c + k].force_N = 1.0 + c;
  }
  Observation still = find(observe(), "still_at_start");
  EXPECT_TRUE(still.holds);
  EXPECT_DOUBLE_EQ(figure(still, "fewest_still_cycles"), 4.0);
  EXPECT_DOUBLE_EQ(figure(still, "largest_force_when_moving_off"), 4.0);
  scenario_.observations->min_still_cycles_at_start = 4;  // "more than" 4: not met
  EXPECT_FALSE(find(observe(), "still_at_start").holds);
}

TEST_F(Observations, VelocityTrackingComparesEachCommandWithTheNextVelocity) {
  scenario_.observations->max_velocity_tracking_fraction = 0.10;
  // Commands 0.5 m/s; the robot reaches 0.5 - 0.07 each time: RMS 0.07 m/s = 10 % of 0.7.
  for (std::size_t c = 0; c < 5; ++c) {
    cycle(0.3 * c, {{0, 0}, {-1, 1}, {-1, -1}}, 0.0, {0.43, 0.43, 0.43});
    for (std::size_t k = 0; k < 3; ++k) result_.trajectory[3 * c + k].commanded = {0.5, 0.0};
  }
  Observation tracking = find(observe(), "velocity_tracking");
  EXPECT_NEAR(figure(tracking, "rms_linear_difference"), 0.07, 1e-12);
  EXPECT_NEAR(figure(tracking, "largest_fraction_of_limit"), 10.0, 1e-9);
  scenario_.observations->max_velocity_tracking_fraction = 0.09;
  EXPECT_FALSE(find(observe(), "velocity_tracking").holds);
}

TEST_F(Observations, SingleFileZoneOrderSlowDownAndLag) {
  scenario_.observations->single_file_zone = box("zone", 10.0, -0.5, 12.0, 0.5);
  scenario_.formation.robot.footprint = {0.5, 0.4};
  // The leader passes first; then `right` (robot 2) enters at cycle 10 and stays to 14;
  // `left` (robot 1) runs at 0.4 m/s until cycle 11, then at 0.2; the leader slows two
  // cycles later. Outside the zone the robots stand far apart.
  for (std::size_t c = 0; c < 20; ++c) {
    const Eigen::Vector2d leader = c < 6 ? Eigen::Vector2d(11.0, 0.0) : Eigen::Vector2d(30.0, 0.0);
    const Eigen::Vector2d right = (c >= 10 && c <= 14) ? Eigen::Vector2d(11.0, 0.0) : Eigen::Vector2d(0.0, -5.0);
    const Eigen::Vector2d left = c >= 17 ? Eigen::Vector2d(11.0, 0.0) : Eigen::Vector2d(0.0, 5.0);
    const double v_left = c >= 11 ? 0.2 : 0.4, v_leader = c >= 13 ? 0.2 : 0.4;
    cycle(0.3 * c, {leader, left, right}, 0.0, {v_leader, v_left, 0.3});
  }
  const std::vector<Observation> all = observe();
  const Observation& single = find(all, "one_at_a_time:zone");
  EXPECT_TRUE(single.holds);
  EXPECT_DOUBLE_EQ(figure(single, "robots_that_passed"), 3.0);
  EXPECT_DOUBLE_EQ(figure(single, "most_footprints_inside_together"), 1.0);
  // left's mean speed over cycles 10-14 (0.4, 0.2 x 4) against 5-9 (0.4): 0.24 / 0.4.
  const Observation& slows = find(all, "second_follower_slows");
  EXPECT_TRUE(slows.holds);
  EXPECT_NEAR(figure(slows, "mean_speed_inside_over_before"), 0.6, 1e-12);
  const Observation& lag = find(all, "slow_down_reaches_leader");
  EXPECT_TRUE(lag.holds);
  EXPECT_DOUBLE_EQ(figure(lag, "lag"), 2.0);
}

TEST_F(Observations, TwoFootprintsInsideTogetherBreakSingleFile) {
  scenario_.observations->single_file_zone = box("zone", 10.0, -0.5, 12.0, 0.5);
  scenario_.formation.robot.footprint = {0.5, 0.4};
  cycle(0.0, {{10.4, 0}, {11.6, 0}, {0, 5}}, 0.0);
  EXPECT_DOUBLE_EQ(figure(find(observe(), "one_at_a_time:zone"), "most_footprints_inside_together"), 2.0);
  EXPECT_FALSE(find(observe(), "one_at_a_time:zone").holds);
}

TEST_F(Observations, AReplanMustTakeThePlanOffTheBlockedStreet) {
  scenario_.observations->blocked_street = box("street", 10.0, -2.0, 20.0, 2.0);
  cycle(0.0, {{0, 0}, {-1, 1}, {-1, -1}}, 0.0);
  result_.plans.push_back({0.0, 0, {{0, 0}, {15, 0}, {30, 0}}});   // through the street
  result_.plans.push_back({5.0, 1, {{5, 0}, {12, 1}, {30, 0}}});   // still through it
  result_.replans = 1;
  EXPECT_FALSE(find(observe(), "replans_around:street").holds);
  result_.plans.push_back({9.0, 2, {{8, 0}, {9, 5}, {30, 5}}});     // around it
  result_.replans = 2;
  const Observation replan = find(observe(), "replans_around:street");
  EXPECT_TRUE(replan.holds);
  EXPECT_DOUBLE_EQ(figure(replan, "first_such_replan_at"), 9.0);
  EXPECT_DOUBLE_EQ(figure(replan, "replans_off_the_street"), 1.0);
}

}  // namespace
}  // namespace harness
