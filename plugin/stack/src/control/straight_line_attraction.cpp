#include "formation/control/straight_line_attraction.h"

#include "formation/common/saturation.h"

namespace formation {

StraightLineAttraction::StraightLineAttraction(const StraightLineAttractionOptions& options)
    : options_(options) {}

void StraightLineAttraction::set_goal(const Eigen::Vector2d& goal_world_m) { goal_world_m_ = goal_world_m; }

void StraightLineAttraction::clear_goal() { goal_world_m_.reset(); }

Attraction StraightLineAttraction::compute(const RobotState& leader, const LaserScan* /*scan*/,
                                           double /*now_s*/) {
  Attraction attraction;
  if (!goal_world_m_) return attraction;
  const Eigen::Vector2d to_goal = *goal_world_m_ - leader.T_world_robot.translation_m;
  if (to_goal.norm() <= options_.goal_tolerance_m) {
    attraction.status = AttractionStatus::kGoalReached;
    return attraction;
  }
  const SaturatedVector force = saturate_norm(options_.gain_N_per_m * to_goal, options_.max_force_N);
  attraction.force_world_N = force.value;
  attraction.saturated = force.saturated;
  attraction.status = AttractionStatus::kDriving;
  return attraction;
}

}  // namespace formation
