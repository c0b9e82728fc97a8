#pragma once

#include <limits>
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

/// Marks "no body is the scanning robot's own" in SimulatedLaser::scan.
constexpr std::size_t kNoOwnBody = std::numeric_limits<std::size_t>::max();

/// Scans a world of walls, robot footprints and people with one robot's laser. Readings
/// get Gaussian noise from the laser's own generator; a beam that hits nothing reads
/// max_range_m, as a SICK reports no echo.
///
/// Bodies and people are tested only on the beams their bounding circles subtend, and each
/// beam's walk through the grid stops at the nearest of them, so a scan among many robots
/// costs little more than one among walls alone. The readings are those of testing every
/// beam against everything (a test checks this).
class SimulatedLaser {
 public:
  SimulatedLaser(const LaserModel& model, std::mt19937_64 generator);

  /// A scan from a robot at `T_world_robot` at time `stamp_s`. `bodies` are the robots'
  /// footprints, of which `own_body` (or kNoOwnBody) is the scanning robot's and is not
  /// seen; `people_centres` are the people, each a cylinder of `person_radius_m`, where
  /// they are at that time.
  formation::LaserScan scan(const formation::Pose2& T_world_robot, double stamp_s, const GridWorld& world,
                            const std::vector<OrientedBox>& bodies, std::size_t own_body,
                            const std::vector<Eigen::Vector2d>& people_centres, double person_radius_m);

  const LaserModel& model() const { return model_; }

 private:
  // Lowers limits_m_ on the beams that the circle of `radius_m` around `centre_world_m`
  // may cross, by `distance(direction)` along each of them.
  template <typename Distance>
  void limit_beams_near(const formation::Pose2& T_world_sensor, const Eigen::Vector2d& centre_world_m,
                        double radius_m, const Distance& distance);

  LaserModel model_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::vector<Eigen::Vector2d> beam_directions_sensor_;  // unit vectors, sensor frame
  std::vector<Eigen::Vector2d> beam_directions_world_;   // of the scan under way
  std::vector<double> limits_m_;                         // nearest body or person per beam
};

}  // namespace harness
