#include "formation/planning/inflated_obstacles.h"

#include "formation/planning/distance_transform.h"

namespace formation {

InflatedObstacles::InflatedObstacles(const OccupancyGrid& fixed_obstacles, const InflationProfile& profile)
    : geometry_(fixed_obstacles.geometry()),
      field_(profile, geometry_.resolution_m, geometry_.cell_count()),
      occupied_(geometry_.cell_count(), kFree) {
  for (std::size_t i = 0; i < occupied_.size(); ++i) {
    if (fixed_obstacles.occupied(geometry_.from_linear(i))) occupied_[i] = kFixed;
  }
  // The fixed obstacles' costs from one distance transform, not a disk spread per cell.
  const std::vector<std::int64_t> squared_cells =
      squared_distance_transform(occupied_, geometry_.width, geometry_.height);
  for (std::size_t i = 0; i < squared_cells.size(); ++i) field_.set_fixed_squared_distance(i, squared_cells[i]);
}

void InflatedObstacles::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* changed) {
  std::uint8_t& state = occupied_[geometry_.linear(c)];
  if (state == kFixed || (state == kOccupied) == occupied) return;
  state = occupied ? kOccupied : kFree;
  field_.spread(
      c, occupied,
      [this](const CellIndex& n) { return geometry_.contains(n) ? geometry_.linear(n) : InflationField::kNoSlot; },
      changed);
}

}  // namespace formation
