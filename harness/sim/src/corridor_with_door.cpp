#include "harness/sim/corridor_with_door.h"

#include <cmath>

namespace harness {

SegmentWorld CorridorWithDoor::world() const {
  const double x0 = -3.0, x1 = length_m - 3.0, half = width_m / 2.0, thickness = 0.2;
  std::vector<Wall> walls{{{x0, -half}, {x1, -half}}, {{x0, half}, {x1, half}}, {{x0, -half}, {x0, half}},
                          {{x1, -half}, {x1, half}}};
  for (const Wall& w : block_walls(wall_x_m, -half, wall_x_m + thickness, door_low_y_m)) walls.push_back(w);
  for (const Wall& w : block_walls(wall_x_m, door_high_y_m, wall_x_m + thickness, half)) walls.push_back(w);
  return SegmentWorld(std::move(walls));
}

formation::GridGeometry CorridorWithDoor::grid(double resolution_m) const {
  formation::GridGeometry g;
  g.origin_world_m = {-4.0, -width_m / 2.0 - 1.0};
  g.resolution_m = resolution_m;
  g.width = static_cast<int>(std::ceil((length_m + 2.0) / resolution_m));
  g.height = static_cast<int>(std::ceil((width_m + 2.0) / resolution_m));
  return g;
}

}  // namespace harness
