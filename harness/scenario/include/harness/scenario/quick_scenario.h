#pragma once

#include <string>

#include <Eigen/Core>

#include "formation/config/config_error.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// The formations quick mode can build.
enum class QuickShape { kTriangle, kLine, kWedge, kColumn, kDiamond };

/// A formation config of `robots` robots (>= 2) in `shape`, `spacing_m` apart (> 0), with
/// every option at its default. Robots are named leader, follower1, ... Shapes, in the
/// leader's frame: line abreast (followers alternately left and right of the leader);
/// column (single file behind); wedge (a V opening backwards); triangle (rows of growing
/// width behind the leader: 1, 2, 3, ...); diamond (rows of two, one, two, ... behind the
/// leader, the rows of two spacing_m to either side: four robots make a diamond). Linear
/// links join each follower to the leader and to the robot placed before it, torsional
/// links join each follower to the leader.
/// The config goes through the same validation as a file's: a count under 2 or a spacing
/// that puts robots on each other throws formation::ConfigError.
formation::FormationConfig quick_formation(QuickShape shape, int robots, double spacing_m);
/// The formation config file quick_formation() parses (every option at its default).
std::string quick_formation_yaml(QuickShape shape, int robots, double spacing_m);

/// A scenario for `map_yaml` (map_server form) with the quick formation, default models,
/// the leader at `start` (x [m], y [m], heading [deg]) and a `goal` [m]; validated like a
/// scenario file (start and goal checked against the map). Its duration is time_budget()'s,
/// from the leader's first E* path.
Scenario quick_scenario(const std::string& map_yaml, const Eigen::Vector3d& start_x_y_heading_deg,
                        const Eigen::Vector2d& goal_world_m, QuickShape shape, int robots, double spacing_m);

}  // namespace harness
