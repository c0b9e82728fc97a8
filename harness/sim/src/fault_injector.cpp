#include "harness/sim/fault_injector.h"

#include <cmath>

namespace harness {

FaultInjector::FaultInjector(const FaultModel& model, std::size_t robot_count, std::mt19937_64 generator)
    : model_(model), generator_(std::move(generator)), drift_m_(robot_count, Eigen::Vector2d::Zero()),
      drift_variance_m2_(robot_count, 0.0) {}

bool FaultInjector::drop_scan() { return uniform_(generator_) < model_.scan_drop_probability; }

void FaultInjector::add_spurious_readings(formation::LaserScan* scan) {
  for (double& range : scan->ranges_m) {
    const double draw = uniform_(generator_), where = uniform_(generator_);
    if (draw < model_.spurious_reading_probability) range *= where;
  }
}

void FaultInjector::drift(formation::RobotIndex robot, double dt_s, formation::RobotState* estimate) {
  const double step = model_.localisation_drift_m_per_sqrt_s * std::sqrt(dt_s);
  const double dx = normal_(generator_), dy = normal_(generator_);
  drift_m_[robot] += step * Eigen::Vector2d(dx, dy);
  drift_variance_m2_[robot] += step * step;
  estimate->T_world_robot.translation_m += drift_m_[robot];
  // The localiser knows how uncertain it has become: its noise and the drift so far.
  estimate->position_sigma_m =
      std::sqrt(estimate->position_sigma_m * estimate->position_sigma_m + drift_variance_m2_[robot]);
}

}  // namespace harness
