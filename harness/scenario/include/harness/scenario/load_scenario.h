#pragma once

#include <optional>
#include <string>

#include "formation/config/config_error.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// Reads and validates a scenario file: the map (map_server YAML or Stage bitmap), the
/// formation config, start, goal and every model's parameters, with the files it names
/// resolved relative to it. Rejects unknown keys, values of the wrong type or out of
/// range, a start pose or goal outside the map or inside a wall, and robots of the rest
/// shape that would start in a wall or overlapping each other. Throws
/// formation::ConfigError naming the file, key and value.
Scenario load_scenario(const std::string& path);

/// Checks what can only be checked once the map and formation are known: start and goal
/// inside the map and free, and the start shape clear of walls and of itself. Called by
/// load_scenario(); exposed for scenarios built in code.
void check_scenario_geometry(const Scenario& scenario);

}  // namespace harness
