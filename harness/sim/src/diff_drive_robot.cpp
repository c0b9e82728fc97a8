#include "harness/sim/diff_drive_robot.h"

#include "formation/robot/base_response.h"

namespace harness {

DiffDriveRobot::DiffDriveRobot(const formation::Pose2& T_world_robot, const formation::RobotModel& model)
    : model_(model), T_world_robot_(T_world_robot) {}

void DiffDriveRobot::step(double dt_s) {
  velocity_ = formation::follow_command(model_, velocity_, command_, dt_s);
  T_world_robot_ = formation::integrate_unicycle(T_world_robot_, velocity_, dt_s);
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
