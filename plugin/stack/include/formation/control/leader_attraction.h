#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formation/common/laser_scan.h"
#include "formation/common/robot_state.h"
#include "formation/control/plan_blockage.h"

namespace formation {

/// What a leader attraction source reports each cycle.
enum class AttractionStatus {
  kNoGoal,           ///< no goal set: G_L = 0
  kDriving,          ///< moving towards the goal
  kGoalReached,      ///< within the goal tolerance: G_L = 0
  kGoalOutsideMap,   ///< the goal lies outside the planner's map: stop
  kGoalInObstacle,   ///< the goal lies in an (inflated) obstacle: stop
  kGoalUnreachable,  ///< no obstacle-free path leads to the goal: stop
  kNoScan,           ///< no usable scan (none, empty, or no valid reading): stop
  kStuck,            ///< no progress for the stuck time: stop
};

/// Short stable name of a status, for logs and reports ("goal_reached", ...).
const char* to_string(AttractionStatus status);

/// True for the statuses that must stop the leader rather than only remove G_L.
bool requires_stop(AttractionStatus status);

/// G_L for one cycle, in world [N], and the source's status.
struct Attraction {
  Eigen::Vector2d force_world_N = Eigen::Vector2d::Zero();
  AttractionStatus status = AttractionStatus::kNoGoal;
  bool saturated = false;
};

/// The global plan an attraction source follows, as callers show it (reports, the Player
/// driver's planner interface); its waypoints come from LeaderAttraction::plan_path_world_m().
struct PlanView {
  /// Whether the last cycle had a path from the leader to the goal.
  bool valid = false;
  /// How many times the plan was repaired because a cell on or beside it became blocked.
  std::size_t replans = 0;
};

/// The source of the leader's goal force G_L (paper, eq. 6). An interface so that the
/// straight-line attraction and the planner-reactor of section III-B are interchangeable
/// in the harness and the Player driver.
class LeaderAttraction {
 public:
  virtual ~LeaderAttraction() = default;

  /// Sets the goal position in world [m].
  virtual void set_goal(const Eigen::Vector2d& goal_world_m) = 0;
  /// Forgets the goal; the attraction becomes zero.
  virtual void clear_goal() = 0;

  /// G_L for the leader at `leader` (its own state, world) given its latest scan (may be
  /// null when none has arrived) at time `now_s` [s].
  virtual Attraction compute(const RobotState& leader, const LaserScan* scan, double now_s) = 0;

  /// The plan the source follows, or nullopt for a source that does not plan.
  virtual std::optional<PlanView> plan() const { return std::nullopt; }
  /// The plan's waypoints from the leader to the goal, world [m], as of the last compute();
  /// empty without a valid plan. Worked out on each call, so callers ask only when they
  /// show it.
  virtual std::vector<Eigen::Vector2d> plan_path_world_m() const { return {}; }

  /// For a source that plans and has a goal: where its way from `leader_world_m` (world
  /// [m]) to the goal is narrowest, or why there is none. Costly (it searches the whole
  /// map): for when the source has given up. nullopt for a source that does not plan.
  virtual std::optional<PlanBlockage> diagnose_blockage(const Eigen::Vector2d& leader_world_m) const {
    (void)leader_world_m;
    return std::nullopt;
  }
};

}  // namespace formation
