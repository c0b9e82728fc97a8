// The motion generator (eq. 10-11): exact integration, closed-form steady state, no
// overshoot, kinodynamic limits and the Pioneer dead band.
#include "formation/motion/motion_generator.h"

#include <cmath>

#include <gtest/gtest.h>

namespace formation {
namespace {

MotionLimits wide_limits() {
  MotionLimits limits;
  limits.max_forward_mps = limits.max_reverse_mps = 100.0;
  limits.max_angular_radps = 100.0;
  limits.max_linear_accel_mps2 = limits.max_angular_accel_radps2 = 1e6;
  limits.deadband_linear_mps = limits.deadband_angular_radps = 0.0;
  return limits;
}

TEST(MotionGenerator, SteadyStateMatchesTheClosedForm) {
  const MotionModelParameters m;
  MotionGenerator generator(m, wide_limits());
  const Eigen::Vector2d force(3.0, -1.5);
  for (int k = 0; k < 2000; ++k) generator.advance(force, 0.1);
  const double v_expected = force.x() * m.wheel_radius_m / (2.0 * m.viscous_friction_Ns);
  const double w_expected = force.y() * m.moment_arm_m * m.wheel_radius_m /
                            (2.0 * m.viscous_friction_Ns * m.half_track_m * m.half_track_m);
  EXPECT_NEAR(generator.state().linear_mps, v_expected, 1e-9);
  EXPECT_NEAR(generator.state().angular_radps, w_expected, 1e-9);
  EXPECT_NEAR(generator.steady_state(force).linear_mps, v_expected, 1e-12);
  EXPECT_NEAR(generator.steady_state(force).angular_radps, w_expected, 1e-12);
}

TEST(MotionGenerator, TimeConstantsFollowFromP) {
  const MotionModelParameters m;
  MotionGenerator generator(m, wide_limits());
  const double tau_v = m.mass_kg * m.wheel_radius_m / (2.0 * m.viscous_friction_Ns);
  EXPECT_NEAR(generator.linear_time_constant_s(), tau_v, 1e-12);
  EXPECT_NEAR(generator.angular_time_constant_s(),
              tau_v / (m.inertial_coefficient_per_m2 * m.half_track_m * m.half_track_m), 1e-12);
}

TEST(MotionGenerator, OneLongStepEqualsManyShortOnes) {
  // Exact integration: the result does not depend on how the interval is cut.
  const Eigen::Vector2d force(2.0, 0.7);
  MotionGenerator coarse(MotionModelParameters{}, wide_limits());
  MotionGenerator fine(MotionModelParameters{}, wide_limits());
  coarse.advance(force, 1.0);
  for (int k = 0; k < 1000; ++k) fine.advance(force, 0.001);
  EXPECT_NEAR(coarse.state().linear_mps, fine.state().linear_mps, 1e-12);
  EXPECT_NEAR(coarse.state().angular_radps, fine.state().angular_radps, 1e-12);
  // And it is the analytic solution x_ss (1 - exp(-t / tau)).
  const double v_ss = coarse.steady_state(force).linear_mps;
  EXPECT_NEAR(coarse.state().linear_mps, v_ss * (1.0 - std::exp(-1.0 / coarse.linear_time_constant_s())), 1e-12);
}

TEST(MotionGenerator, StepResponseRisesMonotonicallyWithoutOvershoot) {
  MotionGenerator generator(MotionModelParameters{}, wide_limits());
  const Eigen::Vector2d force(4.0, 2.0);
  const VelocityCommand target = generator.steady_state(force);
  double previous_v = 0.0, previous_w = 0.0;
  for (int k = 0; k < 300; ++k) {
    const MotionStep step = generator.advance(force, 0.1);
    EXPECT_GE(step.state.linear_mps, previous_v);
    EXPECT_GE(step.state.angular_radps, previous_w);
    EXPECT_LE(step.state.linear_mps, target.linear_mps + 1e-12);
    EXPECT_LE(step.state.angular_radps, target.angular_radps + 1e-12);
    previous_v = step.state.linear_mps;
    previous_w = step.state.angular_radps;
  }
}

TEST(MotionGenerator, VelocityLimitsHold) {
  MotionLimits limits;
  MotionGenerator generator(MotionModelParameters{}, limits);
  MotionStep step;
  for (int k = 0; k < 200; ++k) step = generator.advance({1000.0, 1000.0}, 0.1);
  EXPECT_DOUBLE_EQ(step.command.linear_mps, limits.max_forward_mps);
  EXPECT_DOUBLE_EQ(step.command.angular_radps, limits.max_angular_radps);
  EXPECT_TRUE(step.velocity_limited);
  for (int k = 0; k < 200; ++k) step = generator.advance({-1000.0, -1000.0}, 0.1);
  EXPECT_DOUBLE_EQ(step.command.linear_mps, -limits.max_reverse_mps);
  EXPECT_DOUBLE_EQ(step.command.angular_radps, -limits.max_angular_radps);
}

TEST(MotionGenerator, AccelerationLimitsHold) {
  MotionLimits limits;
  MotionGenerator generator(MotionModelParameters{}, limits);
  double previous_v = 0.0, previous_w = 0.0;
  for (int k = 0; k < 50; ++k) {
    const MotionStep step = generator.advance({1000.0, -1000.0}, 0.1);
    EXPECT_LE(std::abs(step.state.linear_mps - previous_v), limits.max_linear_accel_mps2 * 0.1 + 1e-12);
    EXPECT_LE(std::abs(step.state.angular_radps - previous_w), limits.max_angular_accel_radps2 * 0.1 + 1e-12);
    previous_v = step.state.linear_mps;
    previous_w = step.state.angular_radps;
  }
}

TEST(MotionGenerator, DeadBandSuppressesSmallCommandsWhileTheStateGrows) {
  MotionLimits limits;
  limits.deadband_linear_mps = 0.1;
  MotionGenerator generator(MotionModelParameters{}, limits);
  // 0.6 N settles at 0.05 m/s, inside the dead band: the robot is never told to move.
  for (int k = 0; k < 200; ++k) {
    const MotionStep step = generator.advance({0.6, 0.0}, 0.1);
    EXPECT_EQ(step.command.linear_mps, 0.0);
    if (k > 0) {
      EXPECT_TRUE(step.in_deadband);
    }
  }
  EXPECT_GT(generator.state().linear_mps, 0.04);
  // A larger force lifts the state out of the dead band, and the command follows it.
  MotionStep step;
  for (int k = 0; k < 50; ++k) step = generator.advance({3.0, 0.0}, 0.1);
  EXPECT_GE(step.command.linear_mps, 0.1);
  EXPECT_EQ(step.command.linear_mps, step.state.linear_mps);
}

TEST(MotionGenerator, BrakeDeceleratesAtTheLimitToExactlyZero) {
  MotionLimits limits;
  MotionGenerator generator(MotionModelParameters{}, limits);
  generator.reset({0.6, 0.8});
  double previous = 0.6;
  int steps = 0;
  MotionStep step;
  do {
    step = generator.brake(0.1);
    EXPECT_LE(previous - step.state.linear_mps, limits.max_linear_accel_mps2 * 0.1 + 1e-12);
    previous = step.state.linear_mps;
    ++steps;
  } while ((step.state.linear_mps != 0.0 || step.state.angular_radps != 0.0) && steps < 100);
  EXPECT_EQ(step.command.linear_mps, 0.0);
  EXPECT_EQ(step.command.angular_radps, 0.0);
  EXPECT_EQ(steps, 12);  // 0.6 m/s at 0.5 m/s^2 in 0.1 s steps
}

// Backing up first stops the turn at the angular acceleration limit, then goes straight
// back at the linear one to the speed asked for, even with a reverse limit of 0 (a robot
// that may not drive backward under its forces).
TEST(MotionGenerator, BackUpStopsTurningThenReachesTheAskedReverseSpeedStraight) {
  MotionLimits limits;
  limits.max_reverse_mps = 0.0;
  MotionGenerator generator(MotionModelParameters{}, limits);
  generator.reset({0.0, 0.5});
  MotionStep step = generator.back_up(0.1, 0.0, 0.1);
  EXPECT_EQ(step.state.linear_mps, 0.0);
  EXPECT_NEAR(step.state.angular_radps, 0.5 - limits.max_angular_accel_radps2 * 0.1, 1e-12);
  step = generator.back_up(0.1, 0.0, 0.1);
  step = generator.back_up(0.1, 0.0, 0.1);
  EXPECT_EQ(step.state.angular_radps, 0.0);  // 0.5 rad/s at 2 rad/s^2 in 0.1 s steps
  EXPECT_EQ(step.state.linear_mps, 0.0);
  step = generator.back_up(0.1, 0.0, 0.1);
  EXPECT_NEAR(step.state.linear_mps, -0.05, 1e-12);  // 0.5 m/s^2 for 0.1 s
  for (int k = 0; k < 10; ++k) step = generator.back_up(0.1, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(step.command.linear_mps, -0.1);
  EXPECT_EQ(step.command.angular_radps, 0.0);
  // Forces take over again from there, with no reverse: a backward force stops it.
  step = generator.advance({-5.0, 0.0}, 0.1);
  EXPECT_EQ(step.state.linear_mps, 0.0);
}

// Backing up along an arc goes to the arc's reverse speed and yaw rate together: the yaw
// rate is the curvature times the (negative) speed, whatever the turn it had.
TEST(MotionGenerator, BackUpAlongAnArcReachesItsSpeedAndYawRate) {
  MotionLimits limits;
  limits.max_reverse_mps = 0.0;
  MotionGenerator generator(MotionModelParameters{}, limits);
  generator.reset({0.0, 0.5});
  MotionStep step;
  for (int k = 0; k < 20; ++k) step = generator.back_up(0.1, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(step.command.linear_mps, -0.1);
  EXPECT_DOUBLE_EQ(step.command.angular_radps, -0.2);  // -0.1 m/s along 2 /m
}

}  // namespace
}  // namespace formation
