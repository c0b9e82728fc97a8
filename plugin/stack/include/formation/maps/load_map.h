#pragma once

#include <string>

#include <Eigen/Core>

#include "formation/config/config_error.h"
#include "formation/maps/occupancy_map.h"

namespace formation {

/// The most cells a loaded map may have: 2^26 (8192 x 8192 pixels, 410 m x 410 m at
/// 0.05 m/pixel). An image whose header claims more is refused before it is decoded, so a
/// corrupt or hostile header cannot make the loader allocate gigabytes; every grid the
/// stack builds over the map (planner costs, inflation) scales with this count.
inline constexpr long long kMaxMapCells = 1LL << 26;

/// Reads a map in the map_server YAML form: `image` (PGM or PNG, relative to the YAML
/// file), `resolution` [m/pixel], `origin` [x, y, yaw] (the lower-left pixel's corner in
/// world [m, m, rad]; yaw must be 0), and optionally `negate` (0), `occupied_thresh`
/// (0.65), `free_thresh` (0.196) and `mode` (trinary, the only mode supported). As
/// map_server does, a pixel's occupancy is p = (255 - v) / 255 (v / 255 with negate): above
/// occupied_thresh it is occupied, below free_thresh free, unknown between. Throws
/// ConfigError naming the file, key and value for any problem, including an image that
/// is missing, cannot be decoded or has more than kMaxMapCells pixels.
OccupancyMap load_map_server_yaml(const std::string& yaml_path);

/// Reads a Stage-style bitmap: the image is stretched to `size_m` (width, height) [m] and
/// centred on `centre_world_m`, as Stage's bitmap models are; a pixel darker than mid grey
/// (value < 128) is occupied, any other free. Throws ConfigError for an image that is
/// missing or cannot be decoded, a size that is not positive, or an image or stretched grid
/// of more than kMaxMapCells cells.
OccupancyMap load_stage_bitmap(const std::string& image_path, const Eigen::Vector2d& size_m,
                               const Eigen::Vector2d& centre_world_m);

}  // namespace formation
