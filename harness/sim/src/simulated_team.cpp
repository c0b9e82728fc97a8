#include "harness/sim/simulated_team.h"

#include "harness/sim/seeded_random.h"

namespace harness {

SimulatedTeam::SimulatedTeam(const std::vector<formation::Pose2>& T_world_robot_start, const TeamModels& models,
                             std::uint64_t seed)
    : models_(models),
      radio_(T_world_robot_start.size(), models.radio, component_generator(seed, component_id(Component::kRadio, 0))) {
  for (std::size_t k = 0; k < T_world_robot_start.size(); ++k) {
    robots_.emplace_back(T_world_robot_start[k], models_.robot);
    lasers_.emplace_back(models_.laser, component_generator(seed, component_id(Component::kLaser, k)));
    localisation_generators_.push_back(component_generator(seed, component_id(Component::kLocalisation, k)));
    if (models_.odometry.enabled) {
      std::mt19937_64 odometry_generator = component_generator(seed, component_id(Component::kOdometry, k));
      odometry_.emplace_back(models_.odometry, &odometry_generator);
    }
  }
  estimates_.resize(robots_.size());
}

const std::vector<formation::RobotState>& SimulatedTeam::localise_and_exchange(
    double now_s, const std::function<void(formation::RobotIndex, formation::RobotState*)>& adjust) {
  for (std::size_t k = 0; k < robots_.size(); ++k) {
    estimates_[k] = localise(robots_[k], now_s, models_.localisation, &localisation_generators_[k]);
    if (adjust) adjust(k, &estimates_[k]);
    radio_.broadcast(k, estimates_[k], now_s);
  }
  radio_.deliver(now_s);
  return estimates_;
}

formation::LaserScan SimulatedTeam::scan(formation::RobotIndex k, double now_s, const GridWorld& world,
                                         const std::vector<Eigen::Vector2d>& people_centres, double person_radius_m) {
  // Robots move only in physics steps, so their footprints are gathered once for all the
  // scans between two steps.
  if (!bodies_current_) {
    bodies_.clear();
    for (std::size_t j = 0; j < robots_.size(); ++j) bodies_.push_back(footprint(j));
    bodies_current_ = true;
  }
  return lasers_[k].scan(robots_[k].pose(), now_s, world, bodies_, k, people_centres, person_radius_m);
}

void SimulatedTeam::physics_step(double dt_s) {
  for (std::size_t k = 0; k < robots_.size(); ++k) {
    robots_[k].step(dt_s);
    if (!odometry_.empty()) odometry_[k].integrate(robots_[k].velocity(), dt_s);
  }
  bodies_current_ = false;
}

}  // namespace harness
