#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/maps/occupancy_map.h"
#include "harness/sim/oriented_box.h"

namespace harness {

/// An axis-aligned block of occupied cells, world [m].
struct WallBox {
  Eigen::Vector2d min_world_m;
  Eigen::Vector2d max_world_m;
};

/// Merges a map's occupied cells into few axis-aligned boxes: runs of cells along each
/// row, and runs of equal extent stacked across rows. Every occupied cell lies in exactly
/// one box.
std::vector<WallBox> merge_occupied_cells(const formation::OccupancyMap& map);

/// The result of a continuous check of one motion.
struct SweepContact {
  bool collides = false;
  /// Fraction of the motion, in [0, 1], at which contact begins (1 without contact).
  double time_of_contact = 1.0;
};

/// The collision geometry of the verification, built with FCL: the environment's walls as
/// boxes in a broad-phase structure, and robot footprints as boxes. FCL's headers stay in
/// the implementation.
class CollisionWorld {
 public:
  /// `wall_height_m` and the footprint height only matter to FCL's 3D boxes; all motion
  /// is planar.
  CollisionWorld(const formation::OccupancyMap& map, double wall_height_m);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  std::size_t wall_box_count() const;

  /// Distance between the footprint and the nearest wall [m], 0 when they touch or
  /// overlap; +inf when the map has no walls.
  double clearance_m(const OrientedBox& footprint) const;
  /// The same, told a distance the clearance is below [m] (one measured before, plus the
  /// farthest the footprint has moved since): FCL then passes over the walls farther
  /// than that. The answer is clearance_m(footprint)'s; when the bound proves too low it
  /// is measured again without one.
  double clearance_m(const OrientedBox& footprint, double below_m) const;

  /// Continuous check: does the footprint, moving from its pose to `end` (translation
  /// and rotation interpolated linearly), touch a wall on the way? Conservative
  /// advancement on FCL's distances, so no contact is stepped over; only the walls whose
  /// boxes meet the motion's bound are checked.
  SweepContact sweep(const OrientedBox& footprint, const formation::Pose2& end) const;

  /// Distance between two footprints [m], 0 when they touch or overlap.
  static double distance_between(const OrientedBox& a, const OrientedBox& b);

  /// Continuous check of two footprints both moving over the same interval.
  static SweepContact sweep_pair(const OrientedBox& a, const formation::Pose2& a_end, const OrientedBox& b,
                                 const formation::Pose2& b_end);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The farthest any point of `footprint` can travel while it moves to `end` [m]: the
/// centre's displacement plus the turn times the half diagonal. A clearance larger than
/// this proves the motion collision-free without a continuous check.
double sweep_reach_m(const OrientedBox& footprint, const formation::Pose2& end);

}  // namespace harness
