// E*: the navigation function against the Euclidean distance (and 8-connected Dijkstra,
// to show the difference), incremental repair against recomputation, paths.
#include "formation/planning/estar_planner.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

#include <gtest/gtest.h>

#include "random_buildings.h"

namespace formation {
namespace {

GridGeometry free_grid(int size = 200) {
  GridGeometry g;
  g.resolution_m = 0.5;
  g.width = g.height = size;
  return g;
}

struct Errors {
  double mean = 0.0;
  double max = 0.0;
};

// Relative error of `value(cell)` against the Euclidean distance from each cell centre
// to the goal, over the cells more than 10 cells from it.
template <typename Value>
Errors relative_errors(const GridGeometry& g, const Eigen::Vector2d& goal, const Value& value) {
  double sum = 0.0, max = 0.0;
  std::size_t count = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double truth = (g.centre_of({x, y}) - goal).norm();
      if (truth <= 10.0 * g.resolution_m) continue;
      const double error = std::abs(value({x, y}) - truth) / truth;
      sum += error;
      max = std::max(max, error);
      ++count;
    }
  }
  return {sum / count, max};
}

// 8-connected Dijkstra from the goal's cell: the usual grid navigation function.
std::vector<double> dijkstra8(const GridGeometry& g, const Eigen::Vector2d& goal) {
  std::vector<double> d(g.cell_count(), INFINITY);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  const CellIndex start = g.cell_of(goal);
  d[g.linear(start)] = (g.centre_of(start) - goal).norm();
  queue.push({d[g.linear(start)], g.linear(start)});
  while (!queue.empty()) {
    const auto [dist, i] = queue.top();
    queue.pop();
    if (dist > d[i]) continue;
    const CellIndex c = g.from_linear(i);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !g.contains(n)) continue;
        const double next = dist + g.resolution_m * std::hypot(dx, dy);
        if (next < d[g.linear(n)]) {
          d[g.linear(n)] = next;
          queue.push({next, g.linear(n)});
        }
      }
    }
  }
  return d;
}

TEST(EStar, FreeSpaceValuesTrackTheEuclideanDistance) {
  const GridGeometry g = free_grid();
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(50.13, 50.37), Eigen::Vector2d(1.2, 1.3), Eigen::Vector2d(30.0, 70.6)}) {
    EStarPlanner planner(g, EStarOptions{});
    planner.set_goal(goal);
    planner.repair_all();
    const Errors e = relative_errors(g, goal, [&](const CellIndex& c) { return planner.value(c); });
    EXPECT_LE(e.mean, 0.01) << goal.transpose();
    EXPECT_LE(e.max, 0.03) << goal.transpose();
  }
}

TEST(EStar, IsCloserToEuclideanThanEightConnectedDijkstra) {
  const GridGeometry g = free_grid();
  const Eigen::Vector2d goal(50.13, 50.37);
  EStarPlanner planner(g, EStarOptions{});
  planner.set_goal(goal);
  planner.repair_all();
  const Errors estar = relative_errors(g, goal, [&](const CellIndex& c) { return planner.value(c); });
  const std::vector<double> d = dijkstra8(g, goal);
  const Errors grid = relative_errors(g, goal, [&](const CellIndex& c) { return d[g.linear(c)]; });
  // 8-connected paths are up to about 8 % too long between the axes and the diagonals.
  EXPECT_GT(grid.max, 0.07);
  EXPECT_LT(estar.max, grid.max / 2.0);
  EXPECT_LT(estar.mean, grid.mean / 2.0);
}

using testing::random_buildings;

TEST(EStar, RepairAfterRandomChangesEqualsRecomputation) {
  const GridGeometry g = free_grid();
  std::mt19937 rng(42);
  const Eigen::Vector2d goal(98.0, 98.0), robot(2.0, 2.0);
  std::vector<std::uint8_t> blocked(g.cell_count(), 0);
  EStarPlanner incremental(g, EStarOptions{});
  for (const CellIndex& c : random_buildings(&rng, g, 20)) {
    incremental.set_blocked(c, true);
    blocked[g.linear(c)] = 1;
  }
  incremental.set_goal(goal);
  incremental.repair_until(robot);
  std::uniform_int_distribution<int> position(20, 180), side(1, 6);
  for (int round = 0; round < 12; ++round) {
    // A batch of insertions and removals: a block appears, cells of another vanish.
    const int x0 = position(rng), y0 = position(rng), size = side(rng);
    const bool insert = round % 3 != 2;
    for (int y = y0; y < y0 + size; ++y) {
      for (int x = x0; x < x0 + size; ++x) {
        incremental.set_blocked({x, y}, insert);
        blocked[g.linear({x, y})] = insert;
      }
    }
    incremental.repair_until(robot);
    EStarPlanner scratch(g, EStarOptions{});
    for (std::size_t i = 0; i < blocked.size(); ++i) {
      if (blocked[i]) scratch.set_blocked(g.from_linear(i), true);
    }
    scratch.set_goal(goal);
    scratch.repair_all();
    const CellIndex r = g.cell_of(robot);
    EXPECT_NEAR(incremental.value(r), scratch.value(r), 1e-5 * scratch.value(r)) << "round " << round;
    if (round % 4 == 3) {
      incremental.repair_all();
      EXPECT_TRUE(incremental.fully_consistent());
      for (std::size_t i = 0; i < blocked.size(); ++i) {
        const CellIndex c = g.from_linear(i);
        const double expected = scratch.value(c);
        if (std::isinf(expected)) {
          ASSERT_TRUE(std::isinf(incremental.value(c))) << "round " << round;
        } else {
          ASSERT_NEAR(incremental.value(c), expected, 1e-5 * std::max(1.0, expected)) << "round " << round;
        }
      }
    }
  }
}

TEST(EStar, RepairTouchesOnlyTheAffectedRegion) {
  const GridGeometry g = free_grid();
  std::mt19937 rng(7);
  EStarPlanner planner(g, EStarOptions{});
  for (const CellIndex& c : random_buildings(&rng, g, 20)) planner.set_blocked(c, true);
  const Eigen::Vector2d goal(98.0, 98.0), robot(2.0, 2.0);
  planner.set_goal(goal);
  const std::size_t from_scratch = planner.repair_all();
  // A 2 m x 2 m block across the middle of the path.
  const std::vector<Eigen::Vector2d> path = planner.extract_path(robot);
  const CellIndex middle = g.cell_of(path[path.size() / 2]);
  for (int y = middle.y - 2; y < middle.y + 2; ++y) {
    for (int x = middle.x - 2; x < middle.x + 2; ++x) planner.set_blocked({x, y}, true);
  }
  const std::size_t repair = planner.repair_until(robot);
  // An exact repair raises and lowers the cells downstream of the block whose values
  // depend on it, which for this kernel is a wide cone: about 40 % of a full propagation
  // here (tests/benchmarks/RESULTS.md). It must stay well under half.
  EXPECT_GT(repair, 0u);
  EXPECT_LT(repair * 2, from_scratch) << "repair " << repair << " of " << from_scratch;
}

TEST(EStar, PathInFreeSpaceIsNearlyStraight) {
  const GridGeometry g = free_grid(100);
  EStarPlanner planner(g, EStarOptions{});
  const Eigen::Vector2d goal(40.2, 35.7), start(3.1, 8.4);
  planner.set_goal(goal);
  planner.repair_until(start);
  const std::vector<Eigen::Vector2d> path = planner.extract_path(start);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  EXPECT_LT(length, 1.02 * (goal - start).norm());
}

// On 30 m x 30 m of 0.5 m cells, a wall at x = 15 m (cells 30-31) with a gap at y in
// [24, 26) m, and E* repaired from a start on one side to a goal on the other.
struct WallWithAGap {
  WallWithAGap() : g(free_grid(60)), planner(g, EStarOptions{}) {
    for (int y = 0; y < 60; ++y) {
      if (y >= 48 && y < 52) continue;
      planner.set_blocked({30, y}, true);
      planner.set_blocked({31, y}, true);
    }
    planner.set_goal(goal);
    planner.repair_until(start);
  }
  GridGeometry g;
  EStarPlanner planner;
  const Eigen::Vector2d start{5.0, 5.0}, goal{25.0, 5.0};
};

TEST(EStar, PathGoesAroundAWallThroughItsGap) {
  WallWithAGap scene;
  const GridGeometry& g = scene.g;
  const EStarPlanner& planner = scene.planner;
  const Eigen::Vector2d start = scene.start, goal = scene.goal;
  const std::vector<Eigen::Vector2d> path = planner.extract_path(start);
  ASSERT_FALSE(path.empty());
  bool through_gap = false;
  for (const Eigen::Vector2d& p : path) {
    EXPECT_FALSE(planner.blocked(g.cell_of(p))) << p.transpose();
    if (std::abs(p.x() - 15.5) < 0.5) through_gap |= p.y() >= 24.0 && p.y() < 26.0;
  }
  EXPECT_TRUE(through_gap);
  EXPECT_EQ(path.back(), goal);
}

// A descent with a horizon is the whole path's beginning: it ends at the first waypoint
// past the start that is outside the region and far enough from the robot, or at the goal.
TEST(EStar, PathToAHorizonIsTheWholePathUpToItsFirstWaypointBeyond) {
  WallWithAGap scene;
  const EStarPlanner& planner = scene.planner;
  const Eigen::Vector2d start = scene.start, goal = scene.goal;
  EXPECT_TRUE(planner.reaches_goal(start));
  const std::vector<Eigen::Vector2d> whole = planner.extract_path(start);
  struct Case {
    Eigen::AlignedBox2d region;
    double min_distance_m;
  };
  const Case cases[] = {
      {Eigen::AlignedBox2d(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(9.0, 9.0)), 0.0},
      {Eigen::AlignedBox2d(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(9.0, 9.0)), 12.0},  // beyond the region
      {Eigen::AlignedBox2d(Eigen::Vector2d(4.0, 4.0), Eigen::Vector2d(6.0, 6.0)), 0.5},
      {Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(30.0, 30.0)), 0.0},  // holds the goal
  };
  for (const Case& c : cases) {
    const std::vector<Eigen::Vector2d> ahead =
        planner.extract_path(start, DescentHorizon{c.region, start, c.min_distance_m});
    ASSERT_GE(ahead.size(), 2u);
    ASSERT_LE(ahead.size(), whole.size());
    EXPECT_TRUE(std::equal(ahead.begin(), ahead.end(), whole.begin()));
    const auto beyond = [&](const Eigen::Vector2d& p) {
      return !c.region.contains(p) && (p - start).norm() >= c.min_distance_m;
    };
    for (std::size_t k = 1; k + 1 < ahead.size(); ++k) EXPECT_FALSE(beyond(ahead[k])) << k;
    if (ahead.size() < whole.size()) {
      EXPECT_TRUE(beyond(ahead.back()));
    } else {
      EXPECT_EQ(ahead.back(), goal);
    }
  }
  EXPECT_EQ(planner.extract_path(start, DescentHorizon{cases[3].region, start, 0.0}).size(), whole.size());
  EXPECT_LT(planner.extract_path(start, DescentHorizon{cases[0].region, start, 0.0}).size(), whole.size());
}

TEST(EStar, EnclosedGoalIsUnreachable) {
  const GridGeometry g = free_grid(40);
  EStarPlanner planner(g, EStarOptions{});
  for (int k = 20; k <= 30; ++k) {
    planner.set_blocked({k, 20}, true);
    planner.set_blocked({k, 30}, true);
    planner.set_blocked({20, k}, true);
    planner.set_blocked({30, k}, true);
  }
  planner.set_goal({12.5, 12.5});  // inside the box
  const Eigen::Vector2d start(2.0, 2.0);
  planner.repair_until(start);
  EXPECT_TRUE(std::isinf(planner.value(g.cell_of(start))));
  EXPECT_TRUE(planner.extract_path(start).empty());
}

// Found by UndefinedBehaviorSanitizer: a NaN goal turned into a cell index by an
// out-of-range float-to-int conversion.
TEST(GridGeometry, NonFiniteAndHugePointsFallOutsideEveryGrid) {
  GridGeometry g;
  g.width = g.height = 10;
  g.resolution_m = 0.5;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(std::nan(""), 1.0), Eigen::Vector2d(1.0, INFINITY),
                                  Eigen::Vector2d(1e300, 1.0), Eigen::Vector2d(-1e300, -1e300)}) {
    EXPECT_FALSE(g.contains(g.cell_of(p)));
  }
  EXPECT_EQ(g.cell_of({1.2, 3.9}), (CellIndex{2, 7}));
}

}  // namespace
}  // namespace formation
