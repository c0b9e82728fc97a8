#include "formation/planning/inflated_obstacles.h"

namespace formation {

InflatedObstacles::InflatedObstacles(const GridGeometry& geometry, const InflationProfile& profile)
    : geometry_(geometry),
      field_(profile, geometry.resolution_m, geometry.cell_count()),
      occupied_(geometry.cell_count(), 0) {}

void InflatedObstacles::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* changed) {
  std::uint8_t& state = occupied_[geometry_.linear(c)];
  if ((state != 0) == occupied) return;
  state = occupied ? 1 : 0;
  field_.spread(
      c, occupied,
      [this](const CellIndex& n) { return geometry_.contains(n) ? geometry_.linear(n) : InflationField::kNoSlot; },
      changed);
}

}  // namespace formation
