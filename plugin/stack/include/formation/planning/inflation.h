#pragma once

#include <cstdint>
#include <vector>

#include "formation/planning/grid_geometry.h"

namespace formation {

/// The inflation's rule: a cell whose centre lies `distance_cells` from an obstacle cell's
/// centre is within a radius of `radius_cells` (both in cells; a hair's tolerance).
inline bool within_inflation(double distance_cells, double radius_cells) {
  return distance_cells * distance_cells <= radius_cells * radius_cells + 1e-9;
}

/// Offsets of the cells whose centres lie within `radius_m` of a cell's centre, on cells
/// of `resolution_m` [m].
std::vector<CellIndex> inflation_disk(double radius_m, double resolution_m);

/// Adds (`occupied`) or removes the contribution of obstacle cell `c` to the inflation
/// counts of the cells of `disk` around it. `count_of(cell)` gives a reference to a
/// cell's count, `contains(cell)` whether it exists; cells whose count goes from 0 to 1 or
/// from 1 to 0 (their blocked state flipped) are appended to `flipped`.
template <typename Contains, typename CountOf>
void spread_inflation(const std::vector<CellIndex>& disk, const CellIndex& c, bool occupied, const Contains& contains,
                      const CountOf& count_of, std::vector<CellIndex>* flipped) {
  for (const CellIndex& offset : disk) {
    const CellIndex n{c.x + offset.x, c.y + offset.y};
    if (!contains(n)) continue;
    std::uint16_t& count = count_of(n);
    if (occupied) {
      if (count++ == 0) flipped->push_back(n);
    } else {
      if (--count == 0) flipped->push_back(n);
    }
  }
}

}  // namespace formation
