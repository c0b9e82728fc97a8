#pragma once

#include <optional>

#include "formation/control/leader_attraction.h"

namespace formation {

struct StraightLineAttractionOptions {
  /// Force per metre of distance to the goal [N/m], > 0.
  double gain_N_per_m = 10.0;
  /// Bound on |G_L| [N], > 0. The paper limits G_L by the leader's dynamics. The leader
  /// drags its followers through the links: at speed v each follower needs about
  /// (2b/r + fd) v = 14 v N and the leader 12 v N under the default model, so 20 N moves
  /// a three-robot team at about 0.5 m/s, under a Pioneer 3-AT's 0.7 m/s.
  double max_force_N = 20.0;
  /// Distance to the goal under which it counts as reached [m], > 0.
  double goal_tolerance_m = 0.25;
};

/// G_L pointing straight at the goal, proportional to the distance and bounded. Knows
/// nothing of obstacles: it stands in for the planner-reactor where the way is clear.
class StraightLineAttraction final : public LeaderAttraction {
 public:
  explicit StraightLineAttraction(const StraightLineAttractionOptions& options);

  void set_goal(const Eigen::Vector2d& goal_world_m) override;
  void clear_goal() override;
  Attraction compute(const RobotState& leader, const LaserScan* scan, double now_s) override;

 private:
  StraightLineAttractionOptions options_;
  std::optional<Eigen::Vector2d> goal_world_m_;
};

}  // namespace formation
