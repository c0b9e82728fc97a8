#pragma once

#include <algorithm>

#include "formation/planning/estar_planner.h"
#include "formation/planning/inflation.h"
#include "formation/planning/nearness_diagram.h"
#include "formation/robot/footprint.h"

namespace formation {

/// How a planning level grows obstacles (InflationProfile), from the robot's footprint:
/// lethal at its inscribed radius plus a margin, so any gap the footprint fits through
/// stays open, and a cost that decays beyond, so plans keep to the middle of a passage.
struct PlannerInflationOptions {
  /// Blocked within the footprint's inscribed radius plus this [m], >= 0.
  double lethal_margin_m = 0.05;
  /// The extra cost reaches this far from an obstacle cell's centre [m], >= 0.
  double cost_radius_m = 0.8;
  /// The extra cost just outside the lethal radius (a cell there costs 1 + this), >= 0.
  double cost_scale = 2.0;
  /// The extra cost falls by e every 1 / cost_decay_per_m metres [1/m], >= 0.
  double cost_decay_per_m = 6.0;

  /// The profile for a robot of `footprint` (robot frame, m).
  InflationProfile profile(const Footprint& footprint) const {
    const double lethal_m = footprint.inscribed_radius_m() + lethal_margin_m;
    return {lethal_m, std::max(lethal_m, cost_radius_m), cost_scale, cost_decay_per_m};
  }
  /// These defaults with no cost beyond the lethal radius.
  static PlannerInflationOptions blocking_only() {
    PlannerInflationOptions options;
    options.cost_scale = 0.0;
    return options;
  }
};

/// Parameters of the leader's planner-reactor (paper, section III-B).
struct PlannerReactorOptions {
  /// Global level (E*): obstacles grown into cell costs.
  PlannerInflationOptions global_inflation;
  /// Scan returns within this of a wall of the prior map are that wall, not a new
  /// obstacle [m], >= 0 (at least the next cell). 0.1 m: in Stage a wall is seen up to a
  /// pixel or two off the bitmap's cells, and those returns closed the narrow passage's
  /// 1.0 m zone to E* before the leader moved.
  double prior_wall_tolerance_m = 0.1;
  /// The global map takes each beam up to this range from the sensor [m], > 0. Farther, a
  /// heading error of half a degree (a Pioneer's localisation) puts a return more than the
  /// tolerance above off its wall: a return 6.6 m away landed 0.13 m inside the narrow
  /// passage's 1.0 m zone and closed it to E* (14 of 1000 seeds). 4 m: ND's range.
  double global_map_range_m = 4.0;
  EStarOptions estar;
  /// Local level (D* Lite): a window of window_cells x window_cells cells of local
  /// resolution, moving with the leader (defaults: 160 x 0.05 m = 8 m x 8 m).
  int local_window_cells = 160;
  double local_resolution_m = 0.05;
  /// Local level (D* Lite): blocked as the global level, with no cost beyond by default: on
  /// its 0.05 m cells the cost's disk is seven times the lethal one, and it bought nothing
  /// measurable (docs/decisions.md, "Planner inflation").
  PlannerInflationOptions local_inflation = PlannerInflationOptions::blocking_only();
  /// The window re-centres on the leader when it has drifted this far from its centre [m].
  double recentre_distance_m = 1.0;
  /// The local goal is where the global path leaves the window shrunk by this margin [m];
  /// it is kept until the new one lies farther than local_goal_shift_m from it.
  double local_goal_margin_m = 0.6;
  double local_goal_shift_m = 1.0;
  /// ND aims at the point of the local path this far ahead [m].
  double lookahead_m = 1.0;
  NearnessDiagramOptions nd;
  /// G_L: forward part max_force_N times ND's speed, lateral (turning) part max_force_N
  /// times turn_gain times sin(direction) (the sign of it beyond 90 degrees), the whole
  /// bounded by max_force_N [N]. Within slow_down_distance_m of the goal the forward part
  /// shrinks in proportion, so the leader stops on the goal instead of circling it.
  double max_force_N = 20.0;
  double turn_gain = 1.0;
  double slow_down_distance_m = 1.5;
  /// The forward part shrinks no further than this fraction of it, in [0, 1]: with no
  /// floor the followers' springs, stretched a little, held the slowing leader 0.4 m short
  /// of the goal until the stuck rule stopped the team (every seed of the three corridors).
  double slow_down_min_fraction = 0.3;
  /// The goal counts as reached within this distance [m].
  double goal_tolerance_m = 0.3;
  /// Stuck: the leader has not moved stuck_distance_m in stuck_time_s (as Player's nd) [s].
  /// 40 s: a leader in a narrow passage is held by its springs while its followers sort
  /// out who enters first at the funnel, which takes them up to half a minute; with 15 s
  /// the team stopped in 33 of 100 seeds of the narrow passage (11 of 100 with 40 s).
  double stuck_time_s = 40.0;
  double stuck_distance_m = 0.25;
};

}  // namespace formation
