#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <vector>

#include <Eigen/Core>

#include "formation/planning/local_obstacle_map.h"
#include "formation/planning/rolling_window.h"

namespace formation {

/// D* Lite (Koenig and Likhachev, 2002) on the 8-connected grid of a local obstacle map,
/// inside its rolling window.
///
/// Costs: a move to a side neighbour costs one cell size, to a diagonal one 1.4142 cell
/// sizes [m], times the mean of the two cells' costs per metre (1 away from obstacles, more
/// near them: the map's InflationProfile); a move into a blocked cell or out of the window
/// is impossible, and a diagonal
/// move may not cut the corner of a blocked cell. Costs are kept as integers (10000 and
/// 14142 units a move): with floating-point costs, keys that tie exactly in theory differ
/// by an ulp depending on the order of the sums, the queue then stops a plan one cell
/// early, and the repaired cost drifts from a fresh search's. The search runs from the goal, so the
/// robot (the start) may move and cells may change between plans: each plan repairs only
/// what the changes affect. The window may move too: cells that leave it become
/// impassable and cells that enter it become passable, both as ordinary cell changes.
class DStarLite {
 public:
  /// Plans over `map` (its blocked cells and its window), which must outlive the planner.
  /// The map is read directly, not through a callback: a vertex update reads nine cells.
  explicit DStarLite(const LocalObstacleMap& map);

  /// Restarts the search towards `goal` (a world cell inside the window).
  void set_goal(const CellIndex& goal);
  const std::optional<CellIndex>& goal() const { return goal_; }

  /// Tells the search that these cells changed (their cost changed, or they
  /// entered or left the window). The window passed at construction must already show
  /// its new position.
  void cells_changed(const std::vector<CellIndex>& cells);
  /// The window moved: `entered` are the cells that came in (fresh state).
  void window_moved(const std::vector<CellIndex>& entered);

  /// Plans from `start` (inside the window) to the goal. Returns the cost of the path [m,
  /// weighted by the cells' costs], +inf when there is none. Returns the cells expanded in `expanded` if given.
  double plan(const CellIndex& start, std::size_t* expanded = nullptr);

  /// The path from the start of the last plan to the goal, cell centres in world [m];
  /// empty when there is none.
  std::vector<Eigen::Vector2d> path() const;

  /// g of a cell: its cost-to-goal as far as the search knows [m, weighted].
  double cost_to_goal(const CellIndex& cell) const;

 private:
 public:
  /// Integer path cost: kSideCost per side move, kDiagonalCost per diagonal move.
  using Cost = std::int64_t;
  static constexpr Cost kSideCost = 10000;
  static constexpr Cost kDiagonalCost = 14142;
  static constexpr Cost kInfiniteCost = std::numeric_limits<Cost>::max() / 4;

 private:
  struct Key {
    Cost primary;
    Cost secondary;
    bool operator<(const Key& o) const { return primary < o.primary || (primary == o.primary && secondary < o.secondary); }
    bool operator==(const Key& o) const { return primary == o.primary && secondary == o.secondary; }
  };
  struct Entry {
    Key key;
    std::uint32_t slot;
    bool operator>(const Entry& o) const { return o.key < key || (key == o.key && slot > o.slot); }
  };

  /// A cell's 3 x 3 neighbourhood, index (dy + 1) * 3 + (dx + 1): which cells lie in the
  /// window, their slots, which are blocked and what the others cost (in thousandths), read
  /// once, since the eight moves out of the centre depend on these nine cells and no others.
  struct Neighbourhood {
    std::array<bool, 9> inside{};
    std::array<std::size_t, 9> slot{};  // of the cells inside
    std::array<bool, 9> blocked{};
    std::array<Cost, 9> milli_cost{};
  };
  Neighbourhood neighbourhood(const CellIndex& centre) const;
  /// Cell k of the neighbourhood of `centre`.
  static CellIndex neighbour(const CellIndex& centre, int k) { return {centre.x + k % 3 - 1, centre.y + k / 3 - 1}; }
  /// Cost of the move from the centre of `around` to its cell k (inside the window).
  static Cost edge_cost(const Neighbourhood& around, int k);
  /// Cost to the goal through cell k (inside the window) of `around`.
  Cost cost_through(const Neighbourhood& around, int k) const;

  Cost heuristic(const CellIndex& a, const CellIndex& b) const;
  Key calculate_key(const CellIndex& c) const;
  double to_metres(Cost cost) const;
  void update_vertex(const CellIndex& c);
  /// update_vertex once per cell of a batch of changes: between plans no g changes, so
  /// each cell's rhs and key depend only on its neighbours' g, whatever the order.
  void update_vertex_once(const CellIndex& c);
  void begin_batch();
  // update_vertex_once on each cell inside the window and on its neighbours.
  void update_with_neighbours(const std::vector<CellIndex>& cells);
  void push(const CellIndex& c);
  void reset_slot(std::size_t slot);
  CellIndex world_cell_of_slot(std::size_t slot) const;
  /// Up to 8 neighbours, without allocating: this runs in the search's inner loop.
  struct Neighbours {
    std::array<CellIndex, 8> cells;
    int count = 0;
    const CellIndex* begin() const { return cells.data(); }
    const CellIndex* end() const { return cells.data() + count; }
  };
  Neighbours neighbours(const CellIndex& c) const;

  const LocalObstacleMap& map_;
  const RollingWindow& window_;
  std::optional<CellIndex> goal_;
  std::optional<CellIndex> last_start_;
  CellIndex start_;
  Cost km_ = 0;
  std::vector<Cost> g_;
  std::vector<Cost> rhs_;
  std::vector<Key> queued_key_;  // key of the live queue entry; primary = -1 when none
  std::vector<std::uint32_t> updated_in_batch_;  // the batch that last updated each slot
  std::uint32_t batch_ = 0;
  std::vector<Entry> heap_;
};

}  // namespace formation
