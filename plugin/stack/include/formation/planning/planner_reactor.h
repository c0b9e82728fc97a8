#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formation/control/leader_attraction.h"
#include "formation/environment/scan_points.h"
#include "formation/planning/dstar_lite.h"
#include "formation/planning/estar_planner.h"
#include "formation/planning/global_obstacle_map.h"
#include "formation/planning/local_obstacle_map.h"
#include "formation/planning/nearness_diagram.h"
#include "formation/planning/occupancy_grid.h"

namespace formation {

/// Parameters of the leader's planner-reactor (paper, section III-B).
struct PlannerReactorOptions {
  /// Global level (E*): obstacles are grown by this radius, the robot's plus a margin [m],
  /// >= 0. On 0.5 m cells a radius under 0.5 m blocks the obstacle cells alone, so a
  /// passage one robot wide stays open; the local level keeps the real clearance.
  double global_inflation_radius_m = 0.45;
  EStarOptions estar;
  /// Local level (D* Lite): a window of window_cells x window_cells cells of local
  /// resolution, moving with the leader (defaults: 160 x 0.05 m = 8 m x 8 m).
  int local_window_cells = 160;
  double local_resolution_m = 0.05;
  /// The local map grows obstacles by this radius: a Pioneer's half width plus 5 cm [m].
  double local_inflation_radius_m = 0.30;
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
  /// The goal counts as reached within this distance [m].
  double goal_tolerance_m = 0.3;
  /// Stuck: the leader has not moved stuck_distance_m in stuck_time_s (as Player's nd).
  double stuck_time_s = 15.0;
  double stuck_distance_m = 0.25;
};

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
  /// World frame [m].
  std::vector<Eigen::Vector2d> global_path;
  std::vector<Eigen::Vector2d> local_path;
  std::optional<Eigen::Vector2d> local_goal;
  /// The point ND aimed at, world [m].
  Eigen::Vector2d nd_target = Eigen::Vector2d::Zero();
  NdMotion nd;
};

/// The leader's two-level planner with its reactive step, as a LeaderAttraction: E* on
/// the global grid, D* Lite on a window that moves with the leader, the Nearness Diagram
/// towards a point of the local path, and G_L from ND's direction and speed.
class PlannerReactor final : public LeaderAttraction {
 public:
  /// `prior_map`: the leader's map (obstacles known beforehand; unknown space is free).
  PlannerReactor(const OccupancyGrid& prior_map, const PlannerReactorOptions& options);

  void set_goal(const Eigen::Vector2d& goal_world_m) override;
  void clear_goal() override;
  Attraction compute(const RobotState& leader, const LaserScan* scan, double now_s) override;

  const PlannerStatus& status() const { return status_; }
  const GlobalObstacleMap& global_map() const { return global_map_; }
  const EStarPlanner& global_planner() const { return estar_; }
  const LocalObstacleMap& local_map() const { return local_map_; }

 private:
  Attraction stop(AttractionStatus status);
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
  ScanPoints scan_points_;
  std::vector<CellIndex> flipped_;
  std::vector<CellIndex> entered_;
  bool window_placed_ = false;
  Eigen::Vector2d progress_anchor_m_ = Eigen::Vector2d::Zero();
  std::optional<double> progress_anchor_s_;
};

}  // namespace formation
