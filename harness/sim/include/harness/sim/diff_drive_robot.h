#pragma once

#include <random>

#include "formation/common/pose2.h"
#include "formation/common/robot_state.h"
#include "formation/common/velocity_command.h"
#include "formation/robot/robot_model.h"

namespace harness {

/// The noise of a robot's localisation: each estimate is the true pose plus Gaussian
/// noise of these deviations.
struct LocalisationModel {
  double position_sigma_m = 0.02;
  double heading_sigma_rad = 0.01;
};

/// A simulated differential-drive robot: its true pose and velocity, driven by the last
/// command it received, answering it as the robot model says: the wheels follow a command
/// through the dead band as a first-order lag (RobotModel::actuator_time_constant_s),
/// within the limits' accelerations and speeds.
class DiffDriveRobot {
 public:
  DiffDriveRobot(const formation::Pose2& T_world_robot, const formation::RobotModel& model);

  /// Holds `command` until the next one (ignored once the motors have failed).
  void command(const formation::VelocityCommand& command) {
    if (!motors_failed_) command_ = command;
  }
  /// From now on the motors ignore commands: the robot brakes to rest at its limits.
  void fail_motors() {
    motors_failed_ = true;
    command_ = {};
  }
  const formation::VelocityCommand& last_command() const { return command_; }

  /// Advances the true state by `dt_s` [s]: the command through the dead band, the lag
  /// (exact exponential step), the acceleration and speed limits, then the pose along
  /// the exact arc of the new velocity.
  void step(double dt_s);

  const formation::Pose2& pose() const { return T_world_robot_; }
  /// The true velocity: forward [m/s] and yaw rate [rad/s].
  const formation::VelocityCommand& velocity() const { return velocity_; }

 private:
  formation::RobotModel model_;
  formation::Pose2 T_world_robot_;
  formation::VelocityCommand velocity_;
  formation::VelocityCommand command_;
  bool motors_failed_ = false;
};

/// The robot's own estimate of its state at `stamp_s`, with localisation noise drawn from
/// `generator`; it reports the model's position deviation as its position_sigma_m.
formation::RobotState localise(const DiffDriveRobot& robot, double stamp_s, const LocalisationModel& model,
                               std::mt19937_64* generator);

}  // namespace harness
