#include "formation/control/give_way.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace formation {

GiveWay::GiveWay(const GiveWayOptions& options, const FormationSpec& spec,
                 const std::vector<Eigen::Vector2d>& shape_offsets_leader_m, RobotIndex self, const Footprint& footprint)
    : options_(options),
      side_m_(spec.robot_count(), options.side_m),
      level_m_(0.5 * footprint.length_m),
      yielding_to_(spec.robot_count(), false),
      leader_(spec.leader),
      self_(self) {
  for (RobotIndex k = 0; k < spec.robot_count(); ++k) {
    if (k == self) continue;
    std::optional<double> rest_m;
    if (shape_offsets_leader_m.size() == spec.robot_count()) {
      rest_m = (shape_offsets_leader_m[self] - shape_offsets_leader_m[k]).norm();
    } else {
      for (const LinearLink& link : spec.linear_links) {
        if ((link.a == self && link.b == k) || (link.a == k && link.b == self)) rest_m = link.rest_distance_m;
      }
    }
    if (rest_m) side_m_[k] = std::min(options.side_m, *rest_m - 0.5 * footprint.width_m);
  }
}

bool GiveWay::yields_to_teammate(const ControlInput& input, const InputCheck& inputs) {
  if (!options_.enabled || self_ == leader_) return false;
  Pose2 frame = input.own.T_world_robot;
  const bool leader_fresh = inputs.leader_fresh();
  if (leader_fresh) frame.heading_rad = input.team[leader_]->T_world_robot.heading_rad;
  const auto to_leader_m = [&](const Eigen::Vector2d& p_world_m) {
    return (input.team[leader_]->T_world_robot.translation_m - p_world_m).norm();
  };
  const double own_to_leader_m = leader_fresh ? to_leader_m(input.own.T_world_robot.translation_m) : 0.0;
  bool yields = false;
  for (RobotIndex k = 0; k < side_m_.size(); ++k) {
    const bool was_yielding = yielding_to_[k];
    yielding_to_[k] = false;
    if (k == self_ || k == leader_ || !inputs.fresh(k)) continue;
    const Eigen::Vector2d& p_k = input.team[k]->T_world_robot.translation_m;
    const Eigen::Vector2d q = frame.inverse_transform_point(p_k);
    if (std::abs(q.y()) >= side_m_[k] || std::abs(q.x()) >= options_.along_m) continue;
    // How far k is ahead of this follower: nearer the leader, which a leader turning on the
    // spot does not change; along its own heading without a fresh leader.
    const double lead_m = leader_fresh ? own_to_leader_m - to_leader_m(p_k) : q.x();
    const bool right_of_way = lead_m > level_m_ || (std::abs(lead_m) <= level_m_ && k < self_);
    if (!right_of_way) continue;
    // A pair drawing apart sideways is taking its shape back, not squeezing into one gap: a
    // follower starts to yield only while the two are not drawing apart, and stops once they
    // draw apart faster than it may drive while yielding (the wobble of a squeezed pair is
    // slower).
    const Eigen::Vector2d apart_world_mps = input.team[k]->velocity_world_mps() - input.own.velocity_world_mps();
    const double apart_mps = (q.y() > 0.0 ? 1.0 : -1.0) * frame.rotate_to_child(apart_world_mps).y();
    if (apart_mps > (was_yielding ? options_.speed_mps : 0.0)) continue;
    yielding_to_[k] = true;
    yields = true;
  }
  return yields;
}

}  // namespace formation
