#include "harness/sim/unicycle.h"

#include <cmath>

#include "formation/common/angle.h"

namespace harness {

formation::Pose2 integrate_unicycle(const formation::Pose2& T_world_robot,
                                    const formation::VelocityCommand& velocity, double dt_s) {
  const double theta0 = T_world_robot.heading_rad;
  const double dtheta = velocity.angular_radps * dt_s;
  formation::Pose2 next = T_world_robot;
  if (std::abs(dtheta) < 1e-9) {
    // Straight line; the second-order term keeps the limit w -> 0 smooth.
    const double distance = velocity.linear_mps * dt_s;
    next.translation_m += distance * Eigen::Vector2d(std::cos(theta0 + 0.5 * dtheta),
                                                     std::sin(theta0 + 0.5 * dtheta));
  } else {
    const double radius = velocity.linear_mps / velocity.angular_radps;
    next.translation_m += radius * Eigen::Vector2d(std::sin(theta0 + dtheta) - std::sin(theta0),
                                                   -std::cos(theta0 + dtheta) + std::cos(theta0));
  }
  next.heading_rad = formation::wrap_angle(theta0 + dtheta);
  return next;
}

}  // namespace harness
