#include "random_buildings.h"

#include <algorithm>

namespace formation::testing {

std::vector<CellIndex> random_buildings(std::mt19937* rng, const GridGeometry& g, int count) {
  std::uniform_int_distribution<int> side(4, 12), x_of(0, g.width - 1), y_of(0, g.height - 1);
  std::vector<CellIndex> cells;
  for (int b = 0; b < count; ++b) {
    const int x0 = x_of(*rng), y0 = y_of(*rng), w = side(*rng), h = side(*rng);
    for (int y = y0; y < std::min(g.height, y0 + h); ++y) {
      for (int x = x0; x < std::min(g.width, x0 + w); ++x) {
        if ((x < 15 && y < 15) || (x > g.width - 16 && y > g.height - 16)) continue;
        cells.push_back({x, y});
      }
    }
  }
  return cells;
}

}  // namespace formation::testing
