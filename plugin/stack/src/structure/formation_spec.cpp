#include "formation/structure/formation_spec.h"

#include <cmath>

namespace formation {

std::optional<RobotIndex> FormationSpec::find_robot(const std::string& name) const {
  for (RobotIndex k = 0; k < robot_names.size(); ++k) {
    if (robot_names[k] == name) return k;
  }
  return std::nullopt;
}

bool FormationSpec::linked(RobotIndex robot, RobotIndex other) const {
  const auto joins = [&](RobotIndex a, RobotIndex b) {
    return (a == robot && b == other) || (a == other && b == robot);
  };
  for (const LinearLink& link : linear_links) {
    if (joins(link.a, link.b)) return true;
  }
  for (const TorsionalLink& link : torsional_links) {
    if (joins(link.a, link.b)) return true;
  }
  return false;
}

double rest_distance_from_shape(const std::vector<Eigen::Vector2d>& offsets_leader_m, RobotIndex a,
                                RobotIndex b) {
  return (offsets_leader_m[b] - offsets_leader_m[a]).norm();
}

double rest_angle_from_shape(const std::vector<Eigen::Vector2d>& offsets_leader_m, RobotIndex a,
                             RobotIndex b) {
  const Eigen::Vector2d a_to_b = offsets_leader_m[b] - offsets_leader_m[a];
  return std::atan2(a_to_b.y(), a_to_b.x());
}

}  // namespace formation
