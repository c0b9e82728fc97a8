#pragma once

#include <string>

#include <Eigen/Core>

#include "formation/config/config_error.h"
#include "formation/maps/occupancy_map.h"

namespace formation {

/// Reads a map in the map_server YAML form: `image` (PGM or PNG, relative to the YAML
/// file), `resolution` [m/pixel], `origin` [x, y, yaw] (the lower-left pixel's corner in
/// world [m, m, rad]; yaw must be 0), and optionally `negate` (0), `occupied_thresh`
/// (0.65), `free_thresh` (0.196) and `mode` (trinary, the only mode supported). As
/// map_server does, a pixel's occupancy is p = (255 - v) / 255 (v / 255 with negate): above
/// occupied_thresh it is occupied, below free_thresh free, unknown between. Throws
/// ConfigError naming the file, key and value for any problem, including an image that
/// is missing or cannot be decoded.
OccupancyMap load_map_server_yaml(const std::string& yaml_path);

/// Reads a Stage-style bitmap: the image is stretched to `size_m` (width, height) [m] and
/// centred on `centre_world_m`, as Stage's bitmap models are; a pixel darker than mid grey
/// (value < 128) is occupied, any other free. Throws ConfigError for an image that is
/// missing or cannot be decoded, or a size that is not positive.
OccupancyMap load_stage_bitmap(const std::string& image_path, const Eigen::Vector2d& size_m,
                               const Eigen::Vector2d& centre_world_m);

}  // namespace formation
