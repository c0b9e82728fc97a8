#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/planning/block_counts.h"
#include "formation/planning/inflated_obstacles.h"
#include "formation/planning/occupancy_grid.h"

namespace formation {

/// The global planner's map: the prior map's obstacles, which stay, plus what the
/// leader's scans show, which may come and go, grown into cell costs by an InflationProfile.
///
/// Scan evidence is a per-cell score: a return in a cell adds one (up to 3), a beam
/// crossing it subtracts one (down to 0); a cell becomes an obstacle at 2 and stops being
/// one at 0, so one spurious reading or one missed return changes nothing. Returns within
/// `prior_wall_tolerance_m` of a prior obstacle's cell (at least its 8 neighbours) are
/// taken as that obstacle and add nothing: a wall seen a little off where the map has it.
/// Each beam is used up to `range_m` from the sensor: a return farther than that adds
/// nothing, and the cells beyond it keep their evidence.
class GlobalObstacleMap {
 public:
  /// prior_wall_tolerance_m >= 0 and range_m > 0, in metres.
  GlobalObstacleMap(const OccupancyGrid& prior, const InflationProfile& inflation, double prior_wall_tolerance_m = 0.0,
                    double range_m = std::numeric_limits<double>::infinity());

  const GridGeometry& geometry() const { return inflated_.geometry(); }
  bool blocked(const CellIndex& c) const { return inflated_.blocked(c); }
  /// Cost per metre crossed of cell `c`: +inf when blocked, >= 1 otherwise.
  double cost(const CellIndex& c) const { return inflated_.cost(c); }
  bool prior_obstacle(const CellIndex& c) const { return prior_.occupied(c); }
  /// The obstacle cells before inflation (the prior's and the scans'), row-major.
  std::vector<std::uint8_t> obstacle_mask() const;
  /// Obstacles block the cells whose centres lie within this of theirs [m].
  double lethal_radius_m() const { return lethal_radius_m_; }

  /// The cells whose cost the prior map raises above 1, to seed a planner.
  std::vector<CellIndex> costed_cells() const;

  /// Integrates a scan taken at T_world_robot; appends the cells whose cost changed to
  /// `changed`.
  void integrate(const LaserScan& scan, const Pose2& T_world_robot, std::vector<CellIndex>* changed);

 private:
  void add_evidence(const CellIndex& c, int delta, std::vector<CellIndex>* changed);

  OccupancyGrid prior_;
  InflatedObstacles inflated_;
  std::vector<std::int8_t> score_;
  // Beams walk cell by cell only through blocks with a cell that has evidence to lose.
  BlockCounts scored_in_block_;  // cells with a score above 0
  int tolerance_cells_ = 1;
  double range_m_;
  double lethal_radius_m_;
};

}  // namespace formation
