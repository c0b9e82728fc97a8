#pragma once

#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/robot/robot_model.h"
#include "formation/structure/formation_spec.h"
#include "formation/structure/spring_damper.h"

namespace formation {

/// Options of the link detour (YAML `controller.link_detour`).
struct LinkDetourOptions {
  /// Whether a stalled follower's blocked links pull along the teammates' trails (off:
  /// always straight).
  bool enabled = true;
  /// A teammate's trail keeps a position each time it has gone this far [m], > 0 ...
  double trail_spacing_m = 0.1;
  /// ... over the last this much of its way [m], > trail_spacing_m.
  double trail_length_m = 10.0;
};

/// While a follower is stalled (StallRelief), a linear link whose straight line is blocked
/// pulls it along the teammate's trail instead (beyond the paper): a follower cut off from
/// its teammates by a corner is pulled into the corner's wall, and its environment force
/// pushes it straight back, a minimum of the two it never leaves. Only a stalled follower
/// detours: detouring at every blocked line brought followers along trails close to walls
/// and into turns on the spot beside them (docs/decisions.md, "Link detour").
///
/// Each cycle the fresh linked teammates' positions (world frame, as the radio gives them)
/// extend their trails. A link's line to a teammate is blocked when a point the robot
/// knows of (its scan's returns and remembered returns, less those on linked teammates)
/// lies within the footprint's inscribed radius of it, ahead of the robot. The link then
/// sees the teammate along the line to the newest point of its trail whose line is clear,
/// as far away as the way through that point is long; with no clear point it stays
/// straight. The link's force on the two robots is then no longer equal and opposite.
/// Deterministic: a function of the positions and points given.
class LinkDetour {
 public:
  LinkDetour(const LinkDetourOptions& options, const FormationSpec& spec, RobotIndex self, const Footprint& footprint);

  /// Extends the trails with `endpoints` (InputCheck::endpoints(), world) and writes into
  /// `linear_endpoints` the endpoint each linear link is to see (world, m and m/s): as
  /// given, or, when `stalled`, the detour's. `obstacles_robot_m`: what the robot knows of
  /// round it (robot frame at T_world_robot, m). `detoured[k]`: whether robot k's link was
  /// detoured.
  void apply(const std::vector<std::optional<LinkEndpoint>>& endpoints, const Pose2& T_world_robot,
             const std::vector<Eigen::Vector2d>& obstacles_robot_m, bool stalled,
             std::vector<std::optional<LinkEndpoint>>* linear_endpoints, std::vector<bool>* detoured);

 private:
  struct TrailPoint {
    Eigen::Vector2d p_world_m;
    double along_m;  // the trail's length up to this point
  };
  void extend_trail(RobotIndex k, const Eigen::Vector2d& p_world_m);
  // Whether a known point lies within the clearance of the segment from `from` to `to`
  // (world), ahead of `from`.
  bool blocked(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;

  LinkDetourOptions options_;
  RobotIndex self_;
  double clearance_m_;       // the footprint's inscribed radius
  double teammate_reach_m_;  // returns this near a linked teammate's centre are on it
  std::vector<std::deque<TrailPoint>> trails_;
  std::vector<Eigen::Vector2d> obstacles_world_m_;
};

}  // namespace formation
