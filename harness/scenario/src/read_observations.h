#pragma once

#include "formation/config/detail/yaml_reader.h"
#include "formation/maps/occupancy_map.h"
#include "harness/scenario/observation_spec.h"

namespace harness {

/// Reads a scenario's `observations:` block. Every zone must have a name and at least
/// three corners, enclose an area, and lie inside `map`; errors name the key and value.
ObservationSpec read_observations(const formation::yaml_reader::Context& ctx, const YAML::Node& node,
                                  const formation::OccupancyMap& map);

}  // namespace harness
