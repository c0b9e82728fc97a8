#include "formation/robot/base_response.h"

#include <algorithm>
#include <cmath>

#include "formation/common/angle.h"

namespace formation {
namespace {

// One speed component: dead band, exponential lag towards the target, then limits.
double respond(double current, double commanded, double dead_band, double time_constant_s, double max_step,
               double low, double high, double dt_s) {
  const double target = std::abs(commanded) < dead_band ? 0.0 : commanded;
  const double lagged = target + (current - target) * std::exp(-dt_s / time_constant_s);
  const double limited = std::clamp(lagged, current - max_step, current + max_step);
  return std::clamp(limited, low, high);
}

}  // namespace

VelocityCommand follow_command(const RobotModel& robot, const VelocityCommand& velocity,
                               const VelocityCommand& commanded, double dt_s) {
  const MotionLimits& l = robot.limits;
  VelocityCommand next;
  next.linear_mps = respond(velocity.linear_mps, commanded.linear_mps, l.deadband_linear_mps,
                            robot.actuator_time_constant_s, l.max_linear_accel_mps2 * dt_s, -l.max_reverse_mps,
                            l.max_forward_mps, dt_s);
  next.angular_radps = respond(velocity.angular_radps, commanded.angular_radps, l.deadband_angular_radps,
                               robot.actuator_time_constant_s, l.max_angular_accel_radps2 * dt_s,
                               -l.max_angular_radps, l.max_angular_radps, dt_s);
  return next;
}

Pose2 pose_after(const RobotModel& robot, const VelocityCommand& velocity, const VelocityCommand& commanded,
                 double duration_s) {
  constexpr double kStep_s = 0.01;
  Pose2 T_now_robot;
  VelocityCommand v = velocity;
  for (double t_s = 0.0; t_s < duration_s;) {
    const double dt_s = std::min(kStep_s, duration_s - t_s);
    v = follow_command(robot, v, commanded, dt_s);
    T_now_robot = integrate_unicycle(T_now_robot, v, dt_s);
    t_s += dt_s;
  }
  return T_now_robot;
}

Pose2 integrate_unicycle(const Pose2& T_world_robot, const VelocityCommand& velocity, double dt_s) {
  const double theta0 = T_world_robot.heading_rad;
  const double dtheta = velocity.angular_radps * dt_s;
  Pose2 next = T_world_robot;
  if (std::abs(dtheta) < 1e-9) {
    // Straight line; the second-order term keeps the limit w -> 0 smooth.
    const double distance = velocity.linear_mps * dt_s;
    next.translation_m += distance * Eigen::Vector2d(std::cos(theta0 + 0.5 * dtheta), std::sin(theta0 + 0.5 * dtheta));
  } else {
    const double radius = velocity.linear_mps / velocity.angular_radps;
    next.translation_m += radius * Eigen::Vector2d(std::sin(theta0 + dtheta) - std::sin(theta0),
                                                   -std::cos(theta0 + dtheta) + std::cos(theta0));
  }
  next.heading_rad = wrap_angle(theta0 + dtheta);
  return next;
}

}  // namespace formation
