#pragma once

#include "formation/planning/grid_geometry.h"
#include "harness/sim/segment_world.h"

namespace harness {

/// A straight corridor along +x, closed at both ends, crossed by a 0.2 m thick wall with
/// one door in it: the place where a leader must plan, since the straight line to a goal
/// beyond the wall runs into the wall.
struct CorridorWithDoor {
  double length_m = 27.0;      ///< from x = -3 to x = length - 3
  double width_m = 4.0;        ///< y from -width/2 to width/2
  double wall_x_m = 10.0;      ///< the cross wall's near face
  double door_low_y_m = 0.2;   ///< the door spans [door_low_y, door_high_y]
  double door_high_y_m = 1.8;

  SegmentWorld world() const;
  /// A grid covering the corridor with a margin, at `resolution_m`.
  formation::GridGeometry grid(double resolution_m) const;
};

}  // namespace harness
