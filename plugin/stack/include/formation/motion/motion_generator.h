#pragma once

#include <limits>

#include <Eigen/Core>

#include "formation/common/velocity_command.h"
#include "formation/motion/motion_model.h"

namespace formation {

/// What the motion generator did in one step.
struct MotionStep {
  /// The command to send to the robot: the state after limits, with the dead band applied.
  VelocityCommand command;
  /// The generator's state (v, w) after the step; it keeps integrating inside the dead
  /// band, so a growing force eventually lifts the command out of it.
  VelocityCommand state;
  bool velocity_limited = false;
  bool acceleration_limited = false;
  bool in_deadband = false;
};

/// Bounds on one step's target beyond the robot's limits: what its surroundings allow now.
struct SpeedCaps {
  /// Fastest forward speed [m/s], >= 0.
  double max_forward_mps = std::numeric_limits<double>::infinity();
  /// Fastest yaw rates to the left (counter-clockwise) and to the right, each as a
  /// positive number [rad/s], >= 0.
  double max_left_radps = std::numeric_limits<double>::infinity();
  double max_right_radps = std::numeric_limits<double>::infinity();
};

/// The motion generator of one robot (paper, section V): turns the total force into a
/// feasible (v, w) command.
///
/// Its state x = (v, w) is the velocity reference it integrates; eq. 10 is linear with
/// diagonal P, so for a force held constant over a step dt the exact solution is, per
/// component, x(t+dt) = x_ss + (x(t) - x_ss) exp(-dt / tau) with x_ss and tau from
/// MotionModelParameters. The step is exact for any dt, not an Euler approximation. The
/// result is then limited in acceleration (change per step) and in velocity; the dead
/// band applies only to the command sent.
class MotionGenerator {
 public:
  MotionGenerator(const MotionModelParameters& model, const MotionLimits& limits);

  /// Advances the state by `dt_s` [s] (> 0) under `force_robot_N`, the total force in the
  /// robot frame (x forward, y left) [N].
  MotionStep advance(const Eigen::Vector2d& force_robot_N, double dt_s);
  /// The same, with the target held within `caps` as well as the limits (the
  /// acceleration limit still applies, so a state beyond a cap comes back to it at that
  /// limit).
  MotionStep advance(const Eigen::Vector2d& force_robot_N, double dt_s, const SpeedCaps& caps);
  /// What advance(force_robot_N, dt_s, caps) would return, leaving the state as it is.
  MotionStep preview(const Eigen::Vector2d& force_robot_N, double dt_s, const SpeedCaps& caps) const;

  /// Decelerates the state towards rest at the acceleration limits over `dt_s` [s]: the
  /// safe stop. The command reaches exactly zero once the state enters the dead band.
  MotionStep brake(double dt_s);

  /// Drives the state back along the arc of `curvature_per_m` [1/m] (robot frame, > 0:
  /// the arc driven forward would turn left), towards (-speed_mps, -speed_mps *
  /// curvature_per_m), at the acceleration limits over `dt_s` [s]. Straight back
  /// (curvature 0), while the state still turns it brakes to rest first, so that the robot
  /// backs along the line it faces. `speed_mps` [m/s] >= 0 bounds the reverse speed in
  /// place of the limits' max_reverse_mps: the caller has checked the way back (a follower
  /// backing off over its own track, StallRelief), and bounds it by the robot's own
  /// reverse limit.
  MotionStep back_up(double speed_mps, double curvature_per_m, double dt_s);

  /// Sets the state, for instance to the measured velocity when a robot is taken over.
  void reset(const VelocityCommand& state = {});

  const VelocityCommand& state() const { return state_; }

  /// The unconstrained steady state under a constant force: (F_x r/(2b), F_y h r/(2 b d^2)).
  VelocityCommand steady_state(const Eigen::Vector2d& force_robot_N) const;
  /// m r / (2b) [s].
  double linear_time_constant_s() const;
  /// m r / (2 b k_i d^2) [s].
  double angular_time_constant_s() const;

 private:
  MotionStep limit_and_emit(const VelocityCommand& target, double dt_s, double max_reverse_mps);

  MotionModelParameters model_;
  MotionLimits limits_;
  VelocityCommand state_;
};

}  // namespace formation
