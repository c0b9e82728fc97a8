#include "harness/sim/diff_drive_robot.h"

#include <algorithm>
#include <cmath>

#include "harness/sim/unicycle.h"

namespace harness {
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

DiffDriveRobot::DiffDriveRobot(const formation::Pose2& T_world_robot, const formation::RobotModel& model)
    : model_(model), T_world_robot_(T_world_robot) {}

void DiffDriveRobot::step(double dt_s) {
  const formation::MotionLimits& l = model_.limits;
  velocity_.linear_mps = respond(velocity_.linear_mps, command_.linear_mps, l.deadband_linear_mps,
                                 model_.actuator_time_constant_s, l.max_linear_accel_mps2 * dt_s, -l.max_reverse_mps,
                                 l.max_forward_mps, dt_s);
  velocity_.angular_radps = respond(velocity_.angular_radps, command_.angular_radps, l.deadband_angular_radps,
                                    model_.actuator_time_constant_s, l.max_angular_accel_radps2 * dt_s,
                                    -l.max_angular_radps, l.max_angular_radps, dt_s);
  T_world_robot_ = integrate_unicycle(T_world_robot_, velocity_, dt_s);
}

formation::RobotState localise(const DiffDriveRobot& robot, double stamp_s, const LocalisationModel& model,
                               std::mt19937_64* generator) {
  std::normal_distribution<double> unit(0.0, 1.0);
  formation::RobotState state;
  state.T_world_robot = robot.pose();
  // Three draws every time, in a fixed order, whatever the deviations.
  const double dx = unit(*generator), dy = unit(*generator), dtheta = unit(*generator);
  state.T_world_robot.translation_m += model.position_sigma_m * Eigen::Vector2d(dx, dy);
  state.T_world_robot.heading_rad += model.heading_sigma_rad * dtheta;
  state.linear_velocity_mps = robot.velocity().linear_mps;
  state.angular_velocity_radps = robot.velocity().angular_radps;
  state.stamp_s = stamp_s;
  state.position_sigma_m = model.position_sigma_m;
  return state;
}

}  // namespace harness
