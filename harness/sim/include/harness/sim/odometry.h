#pragma once

#include <random>

#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"

namespace harness {

/// The error of a robot's wheel odometry: the robot's odometry scales its true travel and
/// its true turn by factors of its own, drawn once per run from N(1, sigma) (a wheel
/// radius's and a track width's calibration error). Dead reckoning from them is smooth
/// from step to step and drifts over a run, as a real robot's does.
struct OdometryModel {
  /// Whether the robots have odometry at all; without, the stack keeps its memory of
  /// returns in its localisation's frame.
  bool enabled = true;
  double linear_scale_sigma = 0.01;   ///< of the travel, dimensionless
  double angular_scale_sigma = 0.02;  ///< of the turn, dimensionless
};

/// One robot's wheel odometry: its pose in its odometry frame, whose origin is where the
/// robot started (T_odom_robot is the identity there), dead reckoned along exact arcs from
/// the robot's true velocity scaled by its calibration errors.
class Odometry {
 public:
  /// Draws the robot's two scale factors from `generator` (two draws, in a fixed order,
  /// whatever the deviations).
  Odometry(const OdometryModel& model, std::mt19937_64* generator);

  /// Dead reckons `dt_s` [s] at the robot's true velocity `true_velocity` (m/s, rad/s).
  void integrate(const formation::VelocityCommand& true_velocity, double dt_s);

  /// The robot's pose in its odometry frame [m, rad].
  const formation::Pose2& T_odom_robot() const { return T_odom_robot_; }

 private:
  double linear_scale_;
  double angular_scale_;
  formation::Pose2 T_odom_robot_;
};

}  // namespace harness
