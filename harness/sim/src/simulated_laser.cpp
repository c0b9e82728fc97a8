#include "harness/sim/simulated_laser.h"

#include <algorithm>
#include <cmath>

namespace harness {

SimulatedLaser::SimulatedLaser(const LaserModel& model, std::mt19937_64 generator)
    : model_(model), generator_(std::move(generator)) {}

formation::LaserScan SimulatedLaser::scan(const formation::Pose2& T_world_robot, double stamp_s,
                                          const GridWorld& world, const std::vector<OrientedBox>& others,
                                          const std::vector<Eigen::Vector2d>& people_centres,
                                          double person_radius_m) {
  formation::LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.start_angle_rad = -0.5 * model_.field_of_view_rad;
  scan.angle_increment_rad = model_.angle_increment_rad;
  scan.min_range_m = model_.min_range_m;
  scan.max_range_m = model_.max_range_m;
  scan.T_robot_sensor = model_.T_robot_sensor;
  const std::size_t beams = model_.beam_count();
  scan.ranges_m.resize(beams);
  const formation::Pose2 T_world_sensor = T_world_robot.compose(model_.T_robot_sensor);
  const Eigen::Vector2d origin = T_world_sensor.translation_m;
  for (std::size_t k = 0; k < beams; ++k) {
    const double angle = T_world_sensor.heading_rad + scan.beam_angle_rad(k);
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    double range = world.ray_distance_m(origin, direction, model_.max_range_m);
    for (const OrientedBox& box : others) range = std::min(range, box.ray_distance_m(origin, direction));
    for (const Eigen::Vector2d& centre : people_centres) {
      range = std::min(range, ray_circle_distance_m(origin, direction, centre, person_radius_m));
    }
    // The noise is drawn for every beam, echo or not, so the sequence of draws does not
    // depend on what the beams hit.
    const double noise = model_.range_noise_sigma_m * noise_(generator_);
    scan.ranges_m[k] = range < model_.max_range_m ? std::clamp(range + noise, 0.0, model_.max_range_m) : model_.max_range_m;
  }
  return scan;
}

}  // namespace harness
