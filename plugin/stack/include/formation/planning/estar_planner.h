#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "formation/planning/grid_geometry.h"
#include "formation/planning/indexed_min_heap.h"

namespace formation {

struct EStarOptions {
  /// Cells whose centre lies within this many cells of the goal, and which see the goal
  /// in a straight line over free cells, take the exact Euclidean distance instead of the
  /// interpolated one, >= 0. A point source is where a first-order Eikonal solver makes
  /// most of its error; seeding it exactly keeps the whole function within 1 % (mean) of
  /// the Euclidean distance in free space.
  double exact_seed_radius_cells = 6.0;
  /// Path extraction: length of one gradient-descent step, in cells, > 0.
  double descent_step_cells = 0.5;
};

/// Where a path descent may end before the goal, for a caller that looks at the path only
/// near the robot: at the first waypoint after the start that lies outside `region_world_m`
/// (closed) and at least `min_distance_m` from `from_world_m` (world [m]). The waypoints up
/// to there are those of the whole path.
struct DescentHorizon {
  Eigen::AlignedBox2d region_world_m;
  Eigen::Vector2d from_world_m = Eigen::Vector2d::Zero();
  double min_distance_m = 0.0;
};

/// E*, Philippsen's interpolated and dynamically replanning navigation function, on a
/// grid of cells each with a cost per metre crossed (1 in open space, more near obstacles,
/// +inf when blocked).
///
/// The value of a cell approximates the cost of the cheapest obstacle-free path from its
/// centre to the goal (its length [m] where every cell costs 1): it solves the Eikonal
/// equation |grad T| = c with the first-order upwind interpolation of two neighbours, one
/// along each axis (with H = c h: T = (a + b + sqrt(2H^2 - (a - b)^2)) / 2 when
/// |a - b| < H, min(a, b) + H otherwise),
/// so paths are not bound to the grid's 8 directions. Values are kept as in LPA*: each
/// cell has its value and its one-step lookahead, and changed cells are put on a priority
/// queue, so a change repairs only the cells it affects, and only as far as the query
/// needs: repair_until() stops as soon as the robot's cell is consistent.
///
/// The queue is ordered by value alone. A heuristic towards the robot, as D* Lite uses,
/// does not suit this kernel: a value can exceed its larger upwind neighbour by almost
/// nothing, so no positive heuristic is consistent, and with one the repair turned into a
/// slowly converging refinement (hundreds of times the work of a full propagation).
class EStarPlanner {
 public:
  EStarPlanner(const GridGeometry& geometry, const EStarOptions& options);

  const GridGeometry& geometry() const { return geometry_; }

  /// Sets the goal (world, inside the grid) and restarts propagation from it.
  void set_goal(const Eigen::Vector2d& goal_world_m);
  const std::optional<Eigen::Vector2d>& goal() const { return goal_world_m_; }

  /// Sets a cell's cost per metre crossed, >= 1, or +inf to block it (an inflated
  /// obstacle); the repair happens lazily at the next repair_until() or repair_all(). A
  /// cell blocked or freed near the goal (inside the exact seed disk) restarts
  /// propagation, since it can change which cells see the goal.
  void set_cost(const CellIndex& cell, double cost_per_m);
  /// set_cost with +inf (blocked) or 1 (free).
  void set_blocked(const CellIndex& cell, bool blocked);
  bool blocked(const CellIndex& cell) const { return cost_[geometry_.linear(cell)] == kBlocked; }
  double cost(const CellIndex& cell) const { return cost_[geometry_.linear(cell)]; }

  /// Propagates until the cell holding `robot_world_m` has its final value, or nothing is
  /// left to propagate. Returns the number of cells expanded.
  std::size_t repair_until(const Eigen::Vector2d& robot_world_m);
  /// Propagates until every cell has its final value. Returns the cells expanded.
  std::size_t repair_all();

  /// The navigation function at a cell [m, weighted by the cells' costs]; +inf when blocked
  /// or unreachable. Final only for cells the last repair made consistent.
  double value(const CellIndex& cell) const { return value_[geometry_.linear(cell)]; }
  /// True when nothing is waiting to be propagated.
  bool fully_consistent() const;

  /// True when a path leads from `start_world_m` (world [m]) to the goal: the goal is set
  /// and the start's cell is inside the grid with a finite value. Call after
  /// repair_until(start).
  bool reaches_goal(const Eigen::Vector2d& start_world_m) const;
  /// Follows the gradient of the navigation function from `start_world_m` to the goal;
  /// returns waypoints in world [m], from the start to the goal, about descent_step_cells
  /// apart, or an empty list when !reaches_goal(start). With a `horizon`, the waypoints end
  /// at the horizon's first waypoint past it, or at the goal if that comes first. Call
  /// after repair_until(start).
  std::vector<Eigen::Vector2d> extract_path(const Eigen::Vector2d& start_world_m,
                                            const std::optional<DescentHorizon>& horizon = std::nullopt) const;

 private:
  void reset_values();
  double lookahead(std::size_t index) const;
  void update_cell(std::size_t index);
  void push(std::size_t index);
  bool is_seed(std::size_t index) const { return seed_[index] != 0; }
  template <typename Done>
  std::size_t propagate(const Done& done);
  bool line_of_sight_to_goal(const CellIndex& cell) const;
  Eigen::Vector2d gradient_at(const Eigen::Vector2d& p_cells) const;

  GridGeometry geometry_;
  EStarOptions options_;
  std::optional<Eigen::Vector2d> goal_world_m_;
  static constexpr double kBlocked = std::numeric_limits<double>::infinity();
  std::vector<double> cost_;
  std::vector<std::uint8_t> seed_;
  std::vector<double> value_;
  std::vector<double> rhs_;
  /// Exactly the inconsistent cells, keyed by min(value, rhs).
  IndexedMinHeap queue_;
};

}  // namespace formation
