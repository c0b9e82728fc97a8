#include "harness/sim/odometry.h"

#include "formation/robot/base_response.h"

namespace harness {

Odometry::Odometry(const OdometryModel& model, std::mt19937_64* generator) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double linear_draw = unit(*generator);
  const double angular_draw = unit(*generator);
  linear_scale_ = 1.0 + model.linear_scale_sigma * linear_draw;
  angular_scale_ = 1.0 + model.angular_scale_sigma * angular_draw;
}

void Odometry::integrate(const formation::VelocityCommand& true_velocity, double dt_s) {
  formation::VelocityCommand measured = true_velocity;
  measured.linear_mps *= linear_scale_;
  measured.angular_radps *= angular_scale_;
  T_odom_robot_ = formation::integrate_unicycle(T_odom_robot_, measured, dt_s);
}

}  // namespace harness
