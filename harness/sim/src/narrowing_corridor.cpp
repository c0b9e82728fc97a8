#include "harness/sim/narrowing_corridor.h"

namespace harness {

SegmentWorld NarrowingCorridor::world() const {
  const double wide = wide_width_m / 2.0, narrow = narrow_width_m / 2.0, taper = wide - narrow;
  std::vector<Wall> walls{{{back_wall_x_m, -wide}, {back_wall_x_m, wide}}};
  for (const double side : {1.0, -1.0}) {
    const std::vector<Eigen::Vector2d> outline{
        {back_wall_x_m, side * wide},      {taper_start_x_m, side * wide},
        {narrow_start_x_m(), side * narrow}, {narrow_end_x_m(), side * narrow},
        {narrow_end_x_m() + taper, side * wide}, {end_x_m, side * wide}};
    for (std::size_t k = 0; k + 1 < outline.size(); ++k) walls.push_back({outline[k], outline[k + 1]});
  }
  return SegmentWorld(std::move(walls));
}

}  // namespace harness
