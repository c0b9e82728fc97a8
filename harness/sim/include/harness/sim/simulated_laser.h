#pragma once

#include <random>
#include <vector>

#include "formation/common/laser_scan.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/oriented_box.h"
#include "harness/sim/walking_person.h"

namespace harness {

/// A SICK LMS200 as simulated: geometry, range noise and mounting.
struct LaserModel {
  double field_of_view_rad = M_PI;          ///< 180 degrees
  double angle_increment_rad = M_PI / 180;  ///< 1 degree (0.5 degree mode: M_PI / 360)
  double min_range_m = 0.0;
  double max_range_m = 8.0;
  double range_noise_sigma_m = 0.01;  ///< Gaussian, per reading
  formation::Pose2 T_robot_sensor{{0.16, 0.0}, 0.0};

  std::size_t beam_count() const {
    return static_cast<std::size_t>(std::lround(field_of_view_rad / angle_increment_rad)) + 1;
  }
};

/// Scans a world of walls, robot footprints and people with one robot's laser. Readings
/// get Gaussian noise from the laser's own generator; a beam that hits nothing reads
/// max_range_m, as a SICK reports no echo.
class SimulatedLaser {
 public:
  SimulatedLaser(const LaserModel& model, std::mt19937_64 generator);

  /// A scan from a robot at `T_world_robot` at time `stamp_s`; `others` are the other
  /// robots' footprints and `people` the people, where they are at that time.
  formation::LaserScan scan(const formation::Pose2& T_world_robot, double stamp_s, const GridWorld& world,
                            const std::vector<OrientedBox>& others, const std::vector<Eigen::Vector2d>& people_centres,
                            double person_radius_m);

  const LaserModel& model() const { return model_; }

 private:
  LaserModel model_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace harness
