#pragma once

#include <cmath>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"

namespace formation {

/// Index of a robot in its formation (position in FormationSpec::robot_names).
using RobotIndex = std::size_t;

/// What one robot knows or reports of itself at one instant: the message a teammate
/// receives over the radio, and the controller's own-state input.
struct RobotState {
  /// Pose of the robot's body frame (x forward, y left, centre of the footprint) in world.
  Pose2 T_world_robot;
  /// Forward speed along the body x axis [m/s].
  double linear_velocity_mps = 0.0;
  /// Yaw rate, counter-clockwise positive [rad/s].
  double angular_velocity_radps = 0.0;
  /// Time at which the state was measured, on the formation's common clock [s].
  double stamp_s = 0.0;
  /// One standard deviation of the position estimate's error along each world axis [m],
  /// as the robot's localiser reports it; 0 when it reports none.
  double position_sigma_m = 0.0;

  /// Velocity of the robot's centre in world [m/s]; a differential drive has no lateral
  /// velocity, so it is the forward speed along the heading.
  Eigen::Vector2d velocity_world_mps() const { return linear_velocity_mps * T_world_robot.x_axis(); }
  /// The forward speed and yaw rate as a velocity (the base's, for its predicted motion).
  VelocityCommand velocity() const { return {linear_velocity_mps, angular_velocity_radps}; }

  bool is_finite() const {
    return T_world_robot.is_finite() && std::isfinite(linear_velocity_mps) &&
           std::isfinite(angular_velocity_radps) && std::isfinite(stamp_s) && std::isfinite(position_sigma_m);
  }
};

}  // namespace formation
