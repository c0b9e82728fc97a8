#pragma once

#include <string>

#include <Eigen/Core>

namespace formation {

/// Why a leader's planner found no way to its goal, or where its way is narrowest: what a
/// planner reports when it gives up (goal unreachable, stuck), for people to read.
struct PlanBlockage {
  enum class Kind {
    kNarrowGap,      ///< the best way's narrowest place, at `where_world_m`
    kGoalEnclosed,   ///< no free way at all: the goal's region, walled off, is the smaller
    kStartEnclosed,  ///< no free way at all: the leader's region is the smaller
  };
  Kind kind = Kind::kNarrowGap;
  /// Where the way was looked for from: the leader, world [m].
  Eigen::Vector2d from_world_m = Eigen::Vector2d::Zero();
  /// The narrowest place's cell centre, or the enclosed region's middle, world [m].
  Eigen::Vector2d where_world_m = Eigen::Vector2d::Zero();
  /// kNarrowGap: the free width there, about twice its clearance less a cell [m].
  double gap_width_m = 0.0;
  /// kNarrowGap: the distance from there to the nearest obstacle cell's centre [m].
  double clearance_m = 0.0;
  /// The planner's inflation radius: a cell is open to it only with more clearance [m].
  double inflation_radius_m = 0.0;
  /// A gap at least this wide is open to the planner, however it lies on the grid [m].
  double needed_width_m = 0.0;
  /// kNarrowGap: true when this place closes the way (clearance within the inflation).
  bool blocks_plan = false;
  /// The enclosed region's bounding box, world [m] (both kEnclosed kinds).
  Eigen::Vector2d region_min_world_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d region_max_world_m = Eigen::Vector2d::Zero();
};

/// "goal_enclosed", "start_enclosed" or "narrow_gap".
const char* to_string(PlanBlockage::Kind kind);

/// One sentence for logs: where, how wide, and what the planner needs.
std::string describe(const PlanBlockage& blockage);

}  // namespace formation
