#pragma once

#include <optional>

#include <Eigen/Core>

#include "formation/maps/occupancy_map.h"
#include "formation/planning/planner_reactor_options.h"

namespace harness {

/// How long a run gets, from the leader's first global plan.
struct TimeBudget {
  /// The run's duration [s].
  double duration_s = 0.0;
  /// Length of the leader's first E* path from start to goal [m], or nullopt when E* finds
  /// none (the run will stop at once, goal_unreachable).
  std::optional<double> path_length_m;
};

/// A formation's typical speed, for budgets [m/s]: the triangle of the paper's experiments
/// averages 0.26 m/s on them.
inline constexpr double kTypicalFormationSpeed_mps = 0.3;

/// The budget of a run from `start_world_m` to `goal_world_m` on `leader_map` [m]: the
/// length of the path E* plans there with `planner` for a leader of `footprint` (its own
/// first plan) over kTypicalFormationSpeed_mps, times 2, and at least 60 s.
TimeBudget time_budget(const formation::OccupancyMap& leader_map, const formation::PlannerReactorOptions& planner,
                       const formation::Footprint& footprint, const Eigen::Vector2d& start_world_m,
                       const Eigen::Vector2d& goal_world_m);

}  // namespace harness
