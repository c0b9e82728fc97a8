#include "formation/motion/motion_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {
namespace {

// Moves `from` towards `to` by at most `max_step`; reports whether the bound was hit. A
// step within rounding of the bound lands on `to`, so braking from 0.6 m/s at 0.05 m/s per
// step takes 12 steps, not 12 and a 1e-17 m/s remainder.
double rate_limit(double from, double to, double max_step, bool* limited) {
  const double step = to - from;
  if (std::abs(step) <= max_step * (1.0 + 1e-9)) return to;
  if (step > max_step) {
    *limited = true;
    return from + max_step;
  }
  if (step < -max_step) {
    *limited = true;
    return from - max_step;
  }
  return to;
}

double clamp_flag(double value, double low, double high, bool* limited) {
  if (value > high) {
    *limited = true;
    return high;
  }
  if (value < low) {
    *limited = true;
    return low;
  }
  return value;
}

}  // namespace

MotionGenerator::MotionGenerator(const MotionModelParameters& model, const MotionLimits& limits)
    : model_(model), limits_(limits) {}

double MotionGenerator::linear_time_constant_s() const {
  return model_.mass_kg * model_.wheel_radius_m / (2.0 * model_.viscous_friction_Ns);
}

double MotionGenerator::angular_time_constant_s() const {
  return linear_time_constant_s() /
         (model_.inertial_coefficient_per_m2 * model_.half_track_m * model_.half_track_m);
}

VelocityCommand MotionGenerator::steady_state(const Eigen::Vector2d& force_robot_N) const {
  // x_ss = -P^{-1} Q F, componentwise.
  const double gain = model_.wheel_radius_m / (2.0 * model_.viscous_friction_Ns);
  return {gain * force_robot_N.x(),
          gain * model_.moment_arm_m / (model_.half_track_m * model_.half_track_m) *
              force_robot_N.y()};
}

MotionStep MotionGenerator::advance(const Eigen::Vector2d& force_robot_N, double dt_s) {
  return advance(force_robot_N, dt_s, SpeedCaps{});
}

MotionStep MotionGenerator::advance(const Eigen::Vector2d& force_robot_N, double dt_s, const SpeedCaps& caps) {
  const VelocityCommand steady = steady_state(force_robot_N);
  const double decay_v = std::exp(-dt_s / linear_time_constant_s());
  const double decay_w = std::exp(-dt_s / angular_time_constant_s());
  VelocityCommand target{steady.linear_mps + (state_.linear_mps - steady.linear_mps) * decay_v,
                         steady.angular_radps + (state_.angular_radps - steady.angular_radps) * decay_w};
  target.linear_mps = std::min(target.linear_mps, caps.max_forward_mps);
  target.angular_radps = std::clamp(target.angular_radps, -caps.max_right_radps, caps.max_left_radps);
  return limit_and_emit(target, dt_s, limits_.max_reverse_mps);
}

MotionStep MotionGenerator::preview(const Eigen::Vector2d& force_robot_N, double dt_s, const SpeedCaps& caps) const {
  MotionGenerator copy = *this;
  return copy.advance(force_robot_N, dt_s, caps);
}

MotionStep MotionGenerator::brake(double dt_s) { return limit_and_emit({0.0, 0.0}, dt_s, limits_.max_reverse_mps); }

MotionStep MotionGenerator::back_up(double speed_mps, double curvature_per_m, double dt_s) {
  if (curvature_per_m != 0.0) return limit_and_emit({-speed_mps, -speed_mps * curvature_per_m}, dt_s, speed_mps);
  // A turn still on would swing the robot off the line it backs along: it stops first.
  const double target_mps = state_.angular_radps == 0.0 ? -speed_mps : 0.0;
  return limit_and_emit({target_mps, 0.0}, dt_s, speed_mps);
}

void MotionGenerator::reset(const VelocityCommand& state) { state_ = state; }

MotionStep MotionGenerator::limit_and_emit(const VelocityCommand& target, double dt_s, double max_reverse_mps) {
  MotionStep step;
  double v = rate_limit(state_.linear_mps, target.linear_mps, limits_.max_linear_accel_mps2 * dt_s,
                        &step.acceleration_limited);
  double w = rate_limit(state_.angular_radps, target.angular_radps,
                        limits_.max_angular_accel_radps2 * dt_s, &step.acceleration_limited);
  v = clamp_flag(v, -max_reverse_mps, limits_.max_forward_mps, &step.velocity_limited);
  w = clamp_flag(w, -limits_.max_angular_radps, limits_.max_angular_radps, &step.velocity_limited);
  state_ = {v, w};
  step.state = state_;

  const bool v_dead = std::abs(v) < limits_.deadband_linear_mps;
  const bool w_dead = std::abs(w) < limits_.deadband_angular_radps;
  step.command = {v_dead ? 0.0 : v, w_dead ? 0.0 : w};
  step.in_deadband = (v_dead && v != 0.0) || (w_dead && w != 0.0);
  return step;
}

}  // namespace formation
