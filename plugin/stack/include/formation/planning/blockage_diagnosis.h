#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "formation/control/plan_blockage.h"
#include "formation/planning/grid_geometry.h"

namespace formation {

/// Where the way from `start_world_m` to `goal_world_m` is narrowest on a grid whose
/// obstacle cells are `obstacle` (row-major, GridGeometry::linear; before inflation), for a
/// planner that opens a cell only when no obstacle cell's centre lies within
/// `inflation_radius_m` of its centre, and that moves between edge-sharing cells (as E*).
///
/// The way is the widest one (the path whose least clearance is largest, among paths over
/// cells that are not obstacles); its narrowest cell is the answer, and it closes the way
/// exactly when the planner finds none. The cells within two of the start's do not count:
/// the planner starts from the best of them. Without any path over free cells, the smaller
/// of the start's and the goal's regions is reported as enclosed. Runs in O(N log N) for N
/// cells, once, when a planner has given up. Both points must lie inside the grid.
PlanBlockage find_plan_blockage(const GridGeometry& geometry, const std::vector<std::uint8_t>& obstacle,
                               const Eigen::Vector2d& start_world_m, const Eigen::Vector2d& goal_world_m,
                               double inflation_radius_m);

}  // namespace formation
