#include "formation/planning/inflated_obstacles.h"

#include <cmath>

namespace formation {

InflatedObstacles::InflatedObstacles(const GridGeometry& geometry, double radius_m)
    : geometry_(geometry), counts_(geometry.cell_count(), 0), occupied_(geometry.cell_count(), 0) {
  const double radius_cells = radius_m / geometry.resolution_m;
  const int reach = static_cast<int>(std::ceil(radius_cells));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy <= radius_cells * radius_cells + 1e-9) disk_.push_back({dx, dy});
    }
  }
}

void InflatedObstacles::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* flipped) {
  std::uint8_t& state = occupied_[geometry_.linear(c)];
  if ((state != 0) == occupied) return;
  state = occupied ? 1 : 0;
  for (const CellIndex& offset : disk_) {
    const CellIndex n{c.x + offset.x, c.y + offset.y};
    if (!geometry_.contains(n)) continue;
    std::uint16_t& count = counts_[geometry_.linear(n)];
    if (occupied) {
      if (count++ == 0) flipped->push_back(n);
    } else {
      if (--count == 0) flipped->push_back(n);
    }
  }
}

}  // namespace formation
