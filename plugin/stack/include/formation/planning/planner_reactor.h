#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formation/control/held_scan.h"
#include "formation/control/leader_attraction.h"
#include "formation/environment/scan_points.h"
#include "formation/planning/dstar_lite.h"
#include "formation/planning/estar_planner.h"
#include "formation/planning/global_obstacle_map.h"
#include "formation/planning/local_obstacle_map.h"
#include "formation/planning/nearness_diagram.h"
#include "formation/planning/occupancy_grid.h"
#include "formation/planning/planner_reactor_options.h"

namespace formation {

/// What the planner-reactor did in its last cycle, for callers and reports.
struct PlannerStatus {
  AttractionStatus status = AttractionStatus::kNoGoal;
  /// True when the last cycle had a global path from the leader to the goal.
  bool plan_valid = false;
  /// Replans: cycles in which a cell on the current global path, or next to it, became
  /// blocked, so E* had to repair the plan it was following.
  std::size_t replans = 0;
  std::size_t estar_cells_expanded = 0;
  std::size_t dstar_cells_expanded = 0;
  /// E*'s path from the leader, world [m], as far as the local level and ND look at it:
  /// past the window's goal region and the lookahead, or to the goal. The whole path is
  /// PlannerReactor::plan_path_world_m().
  std::vector<Eigen::Vector2d> global_path_ahead;
  std::vector<Eigen::Vector2d> local_path;
  std::optional<Eigen::Vector2d> local_goal;
  /// The point ND aimed at, world [m].
  Eigen::Vector2d nd_target = Eigen::Vector2d::Zero();
  NdMotion nd;
};

/// The leader's two-level planner with its reactive step, as a LeaderAttraction: E* on
/// the global grid, D* Lite on a window that moves with the leader, the Nearness Diagram
/// towards a point of the local path, and G_L from ND's direction and speed.
///
/// A scan given again (the leader missed the next one) is not integrated into the maps a
/// second time, whose evidence has counted it already; ND sees it placed by the leader's
/// motion since it was first given (HeldScan, in the world frame of the leader's state).
class PlannerReactor final : public LeaderAttraction {
 public:
  /// `prior_map`: the leader's map (obstacles known beforehand; unknown space is free);
  /// `footprint`: the leader's, from which both levels grow obstacles.
  PlannerReactor(const OccupancyGrid& prior_map, const PlannerReactorOptions& options, const Footprint& footprint);

  void set_goal(const Eigen::Vector2d& goal_world_m) override;
  void clear_goal() override;
  Attraction compute(const RobotState& leader, const LaserScan* scan, double now_s) override;
  std::optional<PlanView> plan() const override { return PlanView{status_.plan_valid, status_.replans}; }
  std::vector<Eigen::Vector2d> plan_path_world_m() const override;
  /// On the global map as it is now (the prior and what the scans added), before inflation.
  std::optional<PlanBlockage> diagnose_blockage(const Eigen::Vector2d& leader_world_m) const override;

  const PlannerStatus& status() const { return status_; }
  const GlobalObstacleMap& global_map() const { return global_map_; }
  const EStarPlanner& global_planner() const { return estar_; }
  const LocalObstacleMap& local_map() const { return local_map_; }

 private:
  Attraction stop(AttractionStatus status);
  bool change_blocks_plan() const;
  Eigen::AlignedBox2d local_goal_region() const;
  void update_local_goal(const Eigen::Vector2d& leader_world_m);

  PlannerReactorOptions options_;
  GlobalObstacleMap global_map_;
  EStarPlanner estar_;
  LocalObstacleMap local_map_;
  DStarLite dstar_;
  NearnessDiagram nd_;
  std::optional<Eigen::Vector2d> goal_world_m_;
  std::optional<AttractionStatus> goal_error_;
  PlannerStatus status_;
  // Where the plan of the last cycle that planned starts, world [m]; reset when E* has
  // changed since, or there is no plan.
  std::optional<Eigen::Vector2d> plan_start_world_m_;
  ScanPoints scan_points_;
  HeldScan held_scan_;
  std::vector<CellIndex> changed_;
  std::vector<CellIndex> entered_;
  bool window_placed_ = false;
  Eigen::Vector2d progress_anchor_m_ = Eigen::Vector2d::Zero();
  std::optional<double> progress_anchor_s_;
};

}  // namespace formation
