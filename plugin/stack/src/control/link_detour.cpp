#include "formation/control/link_detour.h"

namespace formation {
namespace {

// How far a teammate's radioed position may be from where its body is [m]: returns
// within its circumradius and this of its centre are taken to be on it.
constexpr double kTeammatePositionTolerance_m = 0.1;

}  // namespace

LinkDetour::LinkDetour(const LinkDetourOptions& options, const FormationSpec& spec, RobotIndex self,
                       const Footprint& footprint)
    : options_(options),
      self_(self),
      clearance_m_(footprint.inscribed_radius_m()),
      teammate_reach_m_(footprint.circumradius_m() + kTeammatePositionTolerance_m),
      trails_(spec.robot_count()) {}

void LinkDetour::extend_trail(RobotIndex k, const Eigen::Vector2d& p_world_m) {
  std::deque<TrailPoint>& trail = trails_[k];
  if (trail.empty()) {
    trail.push_back({p_world_m, 0.0});
    return;
  }
  const double step_m = (p_world_m - trail.back().p_world_m).norm();
  if (step_m < options_.trail_spacing_m) return;
  trail.push_back({p_world_m, trail.back().along_m + step_m});
  while (trail.size() > 2 && trail.back().along_m - trail[1].along_m >= options_.trail_length_m) trail.pop_front();
}

bool LinkDetour::blocked(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  const Eigen::Vector2d along = to - from;
  const double length_sq = along.squaredNorm();
  if (length_sq <= 0.0) return false;
  const double clearance_sq = clearance_m_ * clearance_m_;
  for (const Eigen::Vector2d& o : obstacles_world_m_) {
    const double t = (o - from).dot(along) / length_sq;
    if (t <= 0.0) continue;
    const Eigen::Vector2d nearest = t >= 1.0 ? to : Eigen::Vector2d(from + t * along);
    if ((o - nearest).squaredNorm() < clearance_sq) return true;
  }
  return false;
}

void LinkDetour::apply(const std::vector<std::optional<LinkEndpoint>>& endpoints, const Pose2& T_world_robot,
                       const std::vector<Eigen::Vector2d>& obstacles_robot_m, bool stalled,
                       std::vector<std::optional<LinkEndpoint>>* linear_endpoints, std::vector<bool>* detoured) {
  *linear_endpoints = endpoints;
  detoured->assign(endpoints.size(), false);
  for (RobotIndex k = 0; k < endpoints.size(); ++k) {
    if (k != self_ && endpoints[k]) extend_trail(k, endpoints[k]->p_world_m);
  }
  if (!options_.enabled || !stalled || obstacles_robot_m.empty()) return;

  // What the robot knows of, in world, less the returns on its linked teammates.
  obstacles_world_m_.clear();
  const RigidTransform2 world_robot = T_world_robot.rigid_transform();
  const double reach_sq = teammate_reach_m_ * teammate_reach_m_;
  for (const Eigen::Vector2d& p_robot : obstacles_robot_m) {
    const Eigen::Vector2d p = world_robot.transform_point(p_robot);
    bool on_teammate = false;
    for (RobotIndex k = 0; k < endpoints.size() && !on_teammate; ++k) {
      on_teammate = k != self_ && endpoints[k] && (p - endpoints[k]->p_world_m).squaredNorm() < reach_sq;
    }
    if (!on_teammate) obstacles_world_m_.push_back(p);
  }

  const Eigen::Vector2d& self_m = endpoints[self_]->p_world_m;
  for (RobotIndex k = 0; k < endpoints.size(); ++k) {
    if (k == self_ || !endpoints[k] || !blocked(self_m, endpoints[k]->p_world_m)) continue;
    const std::deque<TrailPoint>& trail = trails_[k];
    const Eigen::Vector2d& other_m = endpoints[k]->p_world_m;
    for (std::size_t i = trail.size(); i-- > 0;) {
      const Eigen::Vector2d& via_m = trail[i].p_world_m;
      const double to_via_m = (via_m - self_m).norm();
      if (to_via_m <= 0.0 || blocked(self_m, via_m)) continue;
      const double way_m = to_via_m + (trail.back().along_m - trail[i].along_m) + (other_m - trail.back().p_world_m).norm();
      (*linear_endpoints)[k]->p_world_m = self_m + (via_m - self_m) * (way_m / to_via_m);
      (*detoured)[k] = true;
      break;
    }
  }
}

}  // namespace formation
