#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace formation {

/// No obstacle cell at all in the grid: the distance a cell then has.
constexpr std::int64_t kNoObstacleSquaredCells = std::numeric_limits<std::int64_t>::max();

/// The squared Euclidean distance [cells^2] from every cell's centre to the nearest centre
/// of a cell where `obstacle` is nonzero, on a `width` x `height` row-major grid
/// (Felzenszwalb and Huttenlocher's lower envelope of parabolas, in integers: exact, and
/// linear in the cell count); kNoObstacleSquaredCells when the grid holds no obstacle.
std::vector<std::int64_t> squared_distance_transform(const std::vector<std::uint8_t>& obstacle, int width, int height);

}  // namespace formation
