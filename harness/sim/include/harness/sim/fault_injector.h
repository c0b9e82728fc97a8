#pragma once

#include <random>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/robot_state.h"
#include "harness/sim/fault_model.h"

namespace harness {

/// Applies a FaultModel's random faults during a run, from its own generator (one of the
/// run's components), so the same seed injects the same faults. Draws happen in a fixed
/// order whatever the levels, so changing one level does not reshuffle the others.
class FaultInjector {
 public:
  FaultInjector(const FaultModel& model, std::size_t robot_count, std::mt19937_64 generator);

  /// Whether this control cycle's scan of one robot is lost.
  bool drop_scan();
  /// Replaces readings of `scan` by spurious short ones, each with the model's probability.
  void add_spurious_readings(formation::LaserScan* scan);
  /// Moves each robot's drift offset on by `dt_s` [s] of random walk and adds it to
  /// `estimate` of robot `robot`, whose position_sigma_m grows by the walk's deviation.
  void drift(formation::RobotIndex robot, double dt_s, formation::RobotState* estimate);

 private:
  FaultModel model_;
  std::mt19937_64 generator_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Eigen::Vector2d> drift_m_;
  std::vector<double> drift_variance_m2_;  // of each axis of drift_m_ [m^2]
};

}  // namespace harness
