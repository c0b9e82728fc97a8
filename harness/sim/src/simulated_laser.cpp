#include "harness/sim/simulated_laser.h"

#include <algorithm>
#include <cmath>

namespace harness {

SimulatedLaser::SimulatedLaser(const LaserModel& model, std::mt19937_64 generator)
    : model_(model), generator_(std::move(generator)) {
  const std::size_t beams = model_.beam_count();
  const double start = -0.5 * model_.field_of_view_rad;
  for (std::size_t k = 0; k < beams; ++k) {
    const double angle = start + static_cast<double>(k) * model_.angle_increment_rad;
    beam_directions_sensor_.emplace_back(std::cos(angle), std::sin(angle));
  }
  beam_directions_world_.resize(beams);
  limits_m_.resize(beams);
}

template <typename Distance>
void SimulatedLaser::limit_beams_near(const formation::Pose2& T_world_sensor, const Eigen::Vector2d& centre_world_m,
                                      double radius_m, const Distance& distance) {
  const Eigen::Vector2d centre_sensor = T_world_sensor.inverse_transform_point(centre_world_m);
  const double d = centre_sensor.norm();
  if (d - radius_m >= model_.max_range_m) return;
  const std::size_t beams = beam_directions_world_.size();
  const auto limit = [&](std::size_t k) { limits_m_[k] = std::min(limits_m_[k], distance(beam_directions_world_[k])); };
  if (d <= radius_m) {
    for (std::size_t k = 0; k < beams; ++k) limit(k);
    return;
  }
  // The beams within the circle's angular half-width, widened by a beam either side
  // against rounding; the interval is tried a turn either way, for scans reaching past
  // +-180 degrees.
  const double half_width = std::asin(radius_m / d);
  const double bearing = std::atan2(centre_sensor.y(), centre_sensor.x());
  const double start = -0.5 * model_.field_of_view_rad, inc = model_.angle_increment_rad;
  for (const double turn : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
    const double first = std::floor((bearing + turn - half_width - start) / inc) - 1.0;
    const double last = std::ceil((bearing + turn + half_width - start) / inc) + 1.0;
    if (last < 0.0 || first > static_cast<double>(beams - 1)) continue;
    const std::size_t k0 = static_cast<std::size_t>(std::max(first, 0.0));
    const std::size_t k1 = static_cast<std::size_t>(std::min(last, static_cast<double>(beams - 1)));
    for (std::size_t k = k0; k <= k1; ++k) limit(k);
  }
}

formation::LaserScan SimulatedLaser::scan(const formation::Pose2& T_world_robot, double stamp_s,
                                          const GridWorld& world, const std::vector<OrientedBox>& bodies,
                                          std::size_t own_body, const std::vector<Eigen::Vector2d>& people_centres,
                                          double person_radius_m) {
  formation::LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.start_angle_rad = -0.5 * model_.field_of_view_rad;
  scan.angle_increment_rad = model_.angle_increment_rad;
  scan.min_range_m = model_.min_range_m;
  scan.max_range_m = model_.max_range_m;
  scan.T_robot_sensor = model_.T_robot_sensor;
  const std::size_t beams = beam_directions_sensor_.size();
  scan.ranges_m.resize(beams);
  const formation::Pose2 T_world_sensor = T_world_robot.compose(model_.T_robot_sensor);
  const Eigen::Vector2d origin = T_world_sensor.translation_m;
  const formation::RigidTransform2 world_sensor = T_world_sensor.rigid_transform();
  for (std::size_t k = 0; k < beams; ++k) {
    beam_directions_world_[k] = world_sensor.rotate_to_parent(beam_directions_sensor_[k]);
  }
  std::fill(limits_m_.begin(), limits_m_.end(), model_.max_range_m);
  for (std::size_t j = 0; j < bodies.size(); ++j) {
    if (j == own_body) continue;
    const OrientedBox& box = bodies[j];
    const double bounding_radius = 0.5 * std::hypot(box.length_m, box.width_m);
    limit_beams_near(T_world_sensor, box.T_world_box.translation_m, bounding_radius,
                     [&](const Eigen::Vector2d& direction) { return box.ray_distance_m(origin, direction); });
  }
  for (const Eigen::Vector2d& centre : people_centres) {
    limit_beams_near(T_world_sensor, centre, person_radius_m, [&](const Eigen::Vector2d& direction) {
      return ray_circle_distance_m(origin, direction, centre, person_radius_m);
    });
  }
  for (std::size_t k = 0; k < beams; ++k) {
    const double range = std::min(limits_m_[k], world.ray_distance_m(origin, beam_directions_world_[k], limits_m_[k]));
    // The noise is drawn for every beam, echo or not, so the sequence of draws does not
    // depend on what the beams hit.
    const double noise = model_.range_noise_sigma_m * noise_(generator_);
    scan.ranges_m[k] = range < model_.max_range_m ? std::clamp(range + noise, 0.0, model_.max_range_m) : model_.max_range_m;
  }
  return scan;
}

}  // namespace harness
