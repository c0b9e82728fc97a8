#include "formation/control/give_way.h"

#include <cmath>

namespace formation {

GiveWay::GiveWay(const GiveWayOptions& options, const FormationSpec& spec, RobotIndex self)
    : options_(options), leader_(spec.leader), self_(self) {}

bool GiveWay::beside_earlier_follower(const ControlInput& input, const InputCheck& inputs) const {
  if (!options_.enabled || self_ == leader_) return false;
  Pose2 frame = input.own.T_world_robot;
  if (inputs.leader_fresh()) frame.heading_rad = input.team[leader_]->T_world_robot.heading_rad;
  for (RobotIndex k = 0; k < self_; ++k) {
    if (k == leader_ || !inputs.fresh(k)) continue;
    const Eigen::Vector2d q = frame.inverse_transform_point(input.team[k]->T_world_robot.translation_m);
    if (q.x() < options_.ahead_m && q.x() > -options_.behind_m && std::abs(q.y()) < options_.side_m) return true;
  }
  return false;
}

}  // namespace formation
