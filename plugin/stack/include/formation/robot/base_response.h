#pragma once

#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"
#include "formation/robot/robot_model.h"

namespace formation {

/// The velocity a robot's base has `dt_s` [s] after `velocity` while it follows
/// `commanded` (forward m/s, yaw rate rad/s): per component, the dead band, then the
/// actuators' first-order lag (RobotModel::actuator_time_constant_s, exact exponential
/// step), then the acceleration and speed limits. The harness's simulated robot moves so,
/// and the safety governor predicts its own motion so.
VelocityCommand follow_command(const RobotModel& robot, const VelocityCommand& velocity,
                               const VelocityCommand& commanded, double dt_s);

/// The robot's pose in its frame of now after `duration_s` [s] (>= 0) in which its base
/// follows `commanded` from `velocity` (follow_command, in steps of 10 ms or less).
Pose2 pose_after(const RobotModel& robot, const VelocityCommand& velocity, const VelocityCommand& commanded,
                 double duration_s);

/// Pose of a differential-drive robot after driving at constant (v, w) for `dt_s` [s]
/// from `T_world_robot`: the exact arc (a straight line when w = 0), no Euler error.
Pose2 integrate_unicycle(const Pose2& T_world_robot, const VelocityCommand& velocity, double dt_s);

}  // namespace formation
