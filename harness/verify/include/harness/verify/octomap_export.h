#pragma once

#include <string>

#include "formation/maps/occupancy_map.h"

namespace harness {

/// Builds an OctoMap OcTree of the map's walls, each occupied cell extruded from the floor
/// to `wall_height_m` [m], at the map's resolution, and writes it as a binary .bt file
/// (octovis opens it). Returns the number of occupied leaves. Throws std::runtime_error
/// when the file cannot be written.
std::size_t write_environment_octree(const formation::OccupancyMap& map, double wall_height_m, const std::string& path);

}  // namespace harness
