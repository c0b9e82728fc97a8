#include "harness/scenario/time_budget.h"

#include <algorithm>

#include "formation/planning/estar_planner.h"
#include "formation/planning/global_obstacle_map.h"

namespace harness {
namespace {

constexpr double kFactor = 2.0;
constexpr double kFloor_s = 60.0;

}  // namespace

TimeBudget time_budget(const formation::OccupancyMap& leader_map, const formation::PlannerReactorOptions& planner,
                       const formation::Footprint& footprint, const Eigen::Vector2d& start_world_m,
                       const Eigen::Vector2d& goal_world_m) {
  // The leader's global level as PlannerReactor builds it, before any scan.
  const formation::OccupancyGrid grid = leader_map.to_occupancy_grid();
  const formation::GlobalObstacleMap global_map(grid, planner.global_inflation.profile(footprint),
                                                planner.prior_wall_tolerance_m, planner.global_map_range_m);
  formation::EStarPlanner estar(grid.geometry(), planner.estar);
  for (const formation::CellIndex& c : global_map.costed_cells()) estar.set_cost(c, global_map.cost(c));
  TimeBudget budget;
  budget.duration_s = kFloor_s;
  const formation::CellIndex goal_cell = global_map.geometry().cell_of(goal_world_m);
  if (!global_map.geometry().contains(goal_cell) || global_map.blocked(goal_cell)) return budget;
  estar.set_goal(goal_world_m);
  estar.repair_until(start_world_m);
  const std::vector<Eigen::Vector2d> path = estar.extract_path(start_world_m);
  if (path.empty()) return budget;
  double length_m = (path.front() - start_world_m).norm();
  for (std::size_t k = 1; k < path.size(); ++k) length_m += (path[k] - path[k - 1]).norm();
  budget.path_length_m = length_m;
  budget.duration_s = std::max(kFloor_s, kFactor * length_m / kTypicalFormationSpeed_mps);
  return budget;
}

}  // namespace harness
