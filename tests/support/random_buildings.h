#pragma once

#include <random>
#include <vector>

#include "formation/planning/grid_geometry.h"

namespace formation::testing {

/// The cells of `count` random rectangular buildings, 4 to 12 cells a side, on grid `g`,
/// keeping the 15 x 15 cells at the lower-left and upper-right corners free for a start
/// and a goal: the setting the E* reference figures were measured on.
std::vector<CellIndex> random_buildings(std::mt19937* rng, const GridGeometry& g, int count);

}  // namespace formation::testing
