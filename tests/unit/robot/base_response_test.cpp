// The base's answer to a command (dead band, actuators' lag, limits) and the pose it drives
// to: the simulator's robot and the governor's predictions read the same model.
#include "formation/robot/base_response.h"

#include <cmath>

#include <gtest/gtest.h>

namespace formation {
namespace {

// A lag's exact step: from rest towards 0.06 m/s for 10 ms (inside the acceleration limit)
// the speed is 0.06 (1 - e^(-0.01 / 0.15)).
TEST(FollowCommand, TheSpeedFollowsTheCommandThroughTheLag) {
  const RobotModel robot;
  const VelocityCommand v = follow_command(robot, {}, {0.06, 0.0}, 0.01);
  EXPECT_NEAR(v.linear_mps, 0.06 * (1.0 - std::exp(-0.01 / robot.actuator_time_constant_s)), 1e-12);
  EXPECT_EQ(v.angular_radps, 0.0);
  // A command below the dead band is a stop; a large one is held to the acceleration limit.
  EXPECT_EQ(follow_command(robot, {}, {0.04, 0.04}, 0.1).linear_mps, 0.0);
  EXPECT_NEAR(follow_command(robot, {}, {0.0, 1.5}, 0.01).angular_radps, 0.02, 1e-12);
}

// Turning at a steady 1 rad/s and driving at a steady 0.5 m/s, the base keeps its speeds and
// drives the exact arc: radius 0.5 m, 1 rad turned in 1 s.
TEST(PoseAfter, ASteadyCommandDrivesItsArc) {
  const RobotModel robot;
  const Pose2 T = pose_after(robot, {0.5, 1.0}, {0.5, 1.0}, 1.0);
  EXPECT_NEAR(T.heading_rad, 1.0, 1e-9);
  EXPECT_NEAR(T.translation_m.x(), 0.5 * std::sin(1.0), 1e-9);
  EXPECT_NEAR(T.translation_m.y(), 0.5 * (1.0 - std::cos(1.0)), 1e-9);
  EXPECT_EQ(pose_after(robot, {0.5, 1.0}, {0.0, 0.0}, 0.0).heading_rad, 0.0);
}

}  // namespace
}  // namespace formation
