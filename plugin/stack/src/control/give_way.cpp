#include "formation/control/give_way.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace formation {

GiveWay::GiveWay(const GiveWayOptions& options, const FormationSpec& spec,
                 const std::vector<Eigen::Vector2d>& shape_offsets_leader_m, RobotIndex self, const Footprint& footprint)
    : options_(options), side_m_(spec.robot_count(), options.side_m), leader_(spec.leader), self_(self) {
  for (RobotIndex k = 0; k < self; ++k) {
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

bool GiveWay::beside_earlier_follower(const ControlInput& input, const InputCheck& inputs) const {
  if (!options_.enabled || self_ == leader_) return false;
  Pose2 frame = input.own.T_world_robot;
  if (inputs.leader_fresh()) frame.heading_rad = input.team[leader_]->T_world_robot.heading_rad;
  for (RobotIndex k = 0; k < self_; ++k) {
    if (k == leader_ || !inputs.fresh(k)) continue;
    const Eigen::Vector2d q = frame.inverse_transform_point(input.team[k]->T_world_robot.translation_m);
    if (q.x() < options_.ahead_m && q.x() > -options_.behind_m && std::abs(q.y()) < side_m_[k]) return true;
  }
  return false;
}

}  // namespace formation
