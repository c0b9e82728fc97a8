#pragma once

namespace formation {

/// Parameters of the paper's motion generator model (eq. 10-11):
///
///   d/dt [v, w] = P [v, w] + Q [F_x, F_y],
///   P = -2b/(m r) diag(1, k_i d^2),  Q = 1/m diag(1, k_i h),
///
/// with F in the robot frame: F_x (forward) drives v, F_y (to the left) acts through the
/// moment arm h and drives w. Each component is a first-order lag, so the response to a
/// constant force never overshoots: v -> F_x r / (2b), w -> F_y h r / (2 b d^2).
///
/// The paper defers b and k_i to its reference [20]. The defaults are ours for a Pioneer
/// 3-AT: m, r, d from the data sheet; b gives a linear time constant m r / (2b) of 1 s and
/// k_i an angular one of 0.3 s, which give the overdamped closed loop described in
/// StructureGains. h sets how hard a side force turns the robot: with h = 0.05 m one
/// newton turns it at about 0.1 rad/s at steady state. With h = d = 0.2 m a side force of
/// 3.6 N already saturated the yaw rate, and followers squeezed into a narrow corridor
/// turned into its walls faster than they could brake (the controller demo showed contact).
struct MotionModelParameters {
  /// m: robot mass [kg], > 0.
  double mass_kg = 12.0;
  /// r: wheel radius [m], > 0 (0.215 m diameter wheels).
  double wheel_radius_m = 0.1075;
  /// d: distance from the robot centre to a wheel (half the track) [m], > 0.
  double half_track_m = 0.2;
  /// h: moment arm of the lateral force [m], > 0.
  double moment_arm_m = 0.05;
  /// b: viscous friction [N s] (the model's 2b/r has units of N s/m), > 0.
  double viscous_friction_Ns = 0.645;
  /// k_i: inertial coefficient [1/m^2], > 0.
  double inertial_coefficient_per_m2 = 83.33;
};

/// Kinodynamic limits applied to the motion generator's output, those of a Pioneer 3-AT.
struct MotionLimits {
  /// Fastest forward speed [m/s], > 0. Pioneer 3-AT: about 0.7 m/s.
  double max_forward_mps = 0.7;
  /// Fastest reverse speed, as a positive number [m/s], >= 0.
  double max_reverse_mps = 0.3;
  /// Fastest yaw rate [rad/s], > 0.
  double max_angular_radps = 1.5;
  /// Largest change of forward speed per second [m/s^2], > 0.
  double max_linear_accel_mps2 = 0.5;
  /// Largest change of yaw rate per second [rad/s^2], > 0.
  double max_angular_accel_radps2 = 2.0;
  /// Dead band: a Pioneer does not move when commanded slower than this, so commands with
  /// |v| below it are sent as 0 [m/s], >= 0. The paper observes it; the value is ours.
  double deadband_linear_mps = 0.05;
  /// Likewise for the yaw rate [rad/s], >= 0.
  double deadband_angular_radps = 0.05;
};

}  // namespace formation
