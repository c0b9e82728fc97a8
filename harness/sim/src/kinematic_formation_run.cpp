#include "harness/sim/kinematic_formation_run.h"

#include <cmath>
#include <stdexcept>

#include "formation/robot/base_response.h"

namespace harness {

KinematicFormationRun::KinematicFormationRun(const formation::FormationConfig& config,
                                             SegmentWorld world, const LaserSpec& laser,
                                             const formation::Pose2& T_world_leader,
                                             const Eigen::Vector2d& goal_world_m,
                                             std::unique_ptr<formation::LeaderAttraction> attraction)
    : config_(config),
      world_(std::move(world)),
      laser_(laser) {
  if (config_.shape_offsets_leader_m.empty()) {
    throw std::invalid_argument("KinematicFormationRun needs a formation config with a shape");
  }
  if (!attraction) attraction = std::make_unique<formation::StraightLineAttraction>(config.attraction);
  attraction->set_goal(goal_world_m);
  const std::size_t count = config_.formation.robot_count();
  cycles_.reserve(count);
  for (formation::RobotIndex k = 0; k < count; ++k) {
    cycles_.emplace_back(config_, k, k == config_.formation.leader ? std::move(attraction) : nullptr);
    formation::RobotState state;
    state.T_world_robot.translation_m = T_world_leader.transform_point(config_.shape_offsets_leader_m[k]);
    state.T_world_robot.heading_rad = T_world_leader.heading_rad;
    states_.push_back(state);
  }
}

void KinematicFormationRun::step() {
  const std::size_t count = states_.size();
  // Every robot decides on the states of the same instant, then all move.
  for (formation::RobotState& state : states_) state.stamp_s = now_s_;
  std::vector<formation::LaserScan> scans(count);
  input_.now_s = now_s_;
  input_.team.assign(states_.begin(), states_.end());
  for (formation::RobotIndex k = 0; k < count; ++k) {
    scans[k] = world_.scan(states_[k].T_world_robot, laser_, now_s_);
    input_.own = states_[k];
    input_.scan = &scans[k];
    cycles_[k].step(&input_);
  }
  const double dt_s = config_.controller.control_period_s;
  for (formation::RobotIndex k = 0; k < count; ++k) {
    const formation::VelocityCommand& command = cycles_[k].output().command;
    states_[k].T_world_robot = formation::integrate_unicycle(states_[k].T_world_robot, command, dt_s);
    states_[k].linear_velocity_mps = command.linear_mps;
    states_[k].angular_velocity_radps = command.angular_radps;
  }
  now_s_ += dt_s;
}

double KinematicFormationRun::formation_error_m() const {
  const formation::Pose2& T_world_leader = states_[config_.formation.leader].T_world_robot;
  double sum_sq = 0.0;
  for (formation::RobotIndex k = 0; k < states_.size(); ++k) {
    const Eigen::Vector2d rest_world = T_world_leader.transform_point(config_.shape_offsets_leader_m[k]);
    sum_sq += (states_[k].T_world_robot.translation_m - rest_world).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(states_.size()));
}

}  // namespace harness
