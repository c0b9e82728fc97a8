#pragma once

#include <Eigen/Core>

#include "formation/maps/occupancy_map.h"

namespace formation::testing {

/// A map of `width` x `height` free cells, each `resolution_m` [m] a side, its lower-left
/// corner at `origin_world_m` [m]: what a test draws its walls into.
OccupancyMap free_map(int width, int height, double resolution_m,
                      const Eigen::Vector2d& origin_world_m = Eigen::Vector2d::Zero());

}  // namespace formation::testing
