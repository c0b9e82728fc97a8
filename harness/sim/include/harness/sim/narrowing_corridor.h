#pragma once

#include "harness/sim/segment_world.h"

namespace harness {

/// A straight corridor along +x that narrows at 45 degrees, stays narrow for a while and
/// widens again at 45 degrees: the simplest place where a formation must deform to pass.
struct NarrowingCorridor {
  double wide_width_m = 4.0;
  double narrow_width_m = 1.6;
  /// Where the first taper begins [m].
  double taper_start_x_m = 8.0;
  double narrow_length_m = 6.0;
  /// The corridor is closed behind at this x and open ahead up to end_x_m [m].
  double back_wall_x_m = -3.0;
  double end_x_m = 30.0;

  /// x where the narrow part begins and ends [m].
  double narrow_start_x_m() const { return taper_start_x_m + (wide_width_m - narrow_width_m) / 2.0; }
  double narrow_end_x_m() const { return narrow_start_x_m() + narrow_length_m; }

  /// The walls, centred on y = 0.
  SegmentWorld world() const;
};

}  // namespace harness
