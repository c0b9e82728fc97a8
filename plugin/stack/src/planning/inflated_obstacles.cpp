#include "formation/planning/inflated_obstacles.h"

#include "formation/planning/inflation.h"

namespace formation {

InflatedObstacles::InflatedObstacles(const GridGeometry& geometry, double radius_m)
    : geometry_(geometry),
      disk_(inflation_disk(radius_m, geometry.resolution_m)),
      counts_(geometry.cell_count(), 0),
      occupied_(geometry.cell_count(), 0) {}

void InflatedObstacles::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* flipped) {
  std::uint8_t& state = occupied_[geometry_.linear(c)];
  if ((state != 0) == occupied) return;
  state = occupied ? 1 : 0;
  spread_inflation(
      disk_, c, occupied, [this](const CellIndex& n) { return geometry_.contains(n); },
      [this](const CellIndex& n) -> std::uint16_t& { return counts_[geometry_.linear(n)]; }, flipped);
}

}  // namespace formation
