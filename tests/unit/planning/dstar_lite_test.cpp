// D* Lite on the moving window: every replan equals A* from scratch on the same grid, and
// moving the window keeps each cell's identity in the world.
#include "formation/planning/dstar_lite.h"

#include <cmath>
#include <queue>
#include <random>

#include <gtest/gtest.h>

#include "formation/planning/local_obstacle_map.h"
#include "harness/sim/segment_world.h"

namespace formation {
namespace {

using Cost = DStarLite::Cost;

// A* from scratch with D* Lite's move rules and integer costs; returns the cost [m].
double astar(const LocalObstacleMap& map, const CellIndex& start, const CellIndex& goal) {
  const RollingWindow& w = map.window();
  if (!w.contains(start) || !w.contains(goal) || map.blocked(start) || map.blocked(goal)) return INFINITY;
  const auto h = [&](const CellIndex& c) -> Cost {
    const Cost dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
    return DStarLite::kSideCost * std::max(dx, dy) + (DStarLite::kDiagonalCost - DStarLite::kSideCost) * std::min(dx, dy);
  };
  std::vector<Cost> g(w.slot_count(), DStarLite::kInfiniteCost);
  using Entry = std::pair<Cost, std::pair<int, int>>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  g[w.slot(start)] = 0;
  open.push({h(start), {start.x, start.y}});
  while (!open.empty()) {
    const auto [f, xy] = open.top();
    open.pop();
    const CellIndex c{xy.first, xy.second};
    if (c == goal) break;
    if (f - h(c) > g[w.slot(c)]) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !w.contains(n) || map.blocked(n)) continue;
        if (dx != 0 && dy != 0 && (map.blocked({c.x + dx, c.y}) || map.blocked({c.x, c.y + dy}))) continue;
        const Cost next = g[w.slot(c)] + (dx != 0 && dy != 0 ? DStarLite::kDiagonalCost : DStarLite::kSideCost);
        if (next < g[w.slot(n)]) {
          g[w.slot(n)] = next;
          open.push({next + h(n), {n.x, n.y}});
        }
      }
    }
  }
  const Cost cost = g[w.slot(goal)];
  return cost >= DStarLite::kInfiniteCost ? INFINITY : cost * w.resolution_m() / DStarLite::kSideCost;
}

void expect_same_cost(double dstar, double reference, const std::string& where) {
  if (std::isinf(reference)) {
    EXPECT_TRUE(std::isinf(dstar)) << where;
  } else {
    EXPECT_NEAR(dstar, reference, 1e-9) << where;
  }
}

struct Fixture {
  LocalObstacleMap map{160, 0.05, InflationProfile::blocking(0.0)};
  DStarLite dstar{map};
  std::vector<CellIndex> flipped, entered;
};

TEST(DStarLite, ReplansEqualAStarAfterRandomChangesAndStartMoves) {
  Fixture f;
  f.map.move_to({-80, -80}, &f.flipped, &f.entered);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cell(-80, 79);
  for (int k = 0; k < 2500; ++k) f.map.set_occupied({cell(rng), cell(rng)}, true, &f.flipped);
  CellIndex goal{70, 70}, start{-70, -70};
  f.map.set_occupied(goal, false, &f.flipped);
  f.map.set_occupied(start, false, &f.flipped);
  f.dstar.set_goal(goal);
  expect_same_cost(f.dstar.plan(start), astar(f.map, start, goal), "initial");
  for (int round = 0; round < 40; ++round) {
    f.flipped.clear();
    for (int k = 0; k < 30; ++k) {
      const CellIndex c{cell(rng), cell(rng)};
      if (c != goal) f.map.set_occupied(c, rng() % 2 == 0, &f.flipped);
    }
    start = {start.x + 1, start.y + (round % 2)};
    f.map.set_occupied(start, false, &f.flipped);
    f.dstar.cells_changed(f.flipped);
    expect_same_cost(f.dstar.plan(start), astar(f.map, start, goal), "round " + std::to_string(round));
  }
}

TEST(DStarLite, PathIsConnectedFreeAndAsLongAsItsCost) {
  Fixture f;
  f.map.move_to({0, 0}, &f.flipped, &f.entered);
  for (int y = 10; y < 150; ++y) f.map.set_occupied({80, y}, true, &f.flipped);  // a wall
  f.dstar.set_goal({150, 80});
  const double cost = f.dstar.plan({10, 80});
  const std::vector<Eigen::Vector2d> path = f.dstar.path();
  ASSERT_FALSE(path.empty());
  double length = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const CellIndex c = f.map.window().cell_of(path[k]);
    EXPECT_FALSE(f.map.blocked(c));
    if (k > 0) {
      const CellIndex p = f.map.window().cell_of(path[k - 1]);
      ASSERT_LE(std::max(std::abs(c.x - p.x), std::abs(c.y - p.y)), 1);
      length += (c.x != p.x && c.y != p.y) ? 0.05 * 1.4142 : 0.05;
    }
  }
  EXPECT_NEAR(length, cost, 1e-9);
  EXPECT_EQ(f.map.window().cell_of(path.back()), (CellIndex{150, 80}));
}

TEST(DStarLite, MovingTheWindowKeepsPlansEqualToAStar) {
  Fixture f;
  f.map.move_to({-80, -80}, &f.flipped, &f.entered);
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> cell(-80, 120);
  CellIndex goal{60, 10}, start{-60, -10};
  f.dstar.set_goal(goal);
  for (int step = 0; step < 8; ++step) {
    f.flipped.clear();
    f.entered.clear();
    // Obstacles all over the world; those outside the window are ignored by the map.
    for (int k = 0; k < 400; ++k) {
      const CellIndex c{cell(rng), cell(rng) - 40};
      if (c != goal && c != start) f.map.set_occupied(c, true, &f.flipped);
    }
    f.dstar.cells_changed(f.flipped);
    expect_same_cost(f.dstar.plan(start), astar(f.map, start, goal), "step " + std::to_string(step));
    f.flipped.clear();
    f.map.move_to({f.map.window().min_cell().x + 5, f.map.window().min_cell().y}, &f.flipped, &f.entered);
    f.dstar.window_moved(f.entered);
    f.dstar.cells_changed(f.flipped);
    start = {start.x + 5, start.y};
    f.map.set_occupied(start, false, &f.flipped);
    f.dstar.cells_changed(f.flipped);
    expect_same_cost(f.dstar.plan(start), astar(f.map, start, goal), "moved " + std::to_string(step));
  }
}

TEST(LocalObstacleMap, MovingTheWindowKeepsEveryCellWhereItIsInTheWorld) {
  LocalObstacleMap map(40, 0.05, InflationProfile::blocking(0.0));  // starts with its min cell at (0, 0)
  std::vector<CellIndex> flipped, entered;
  const std::vector<CellIndex> obstacles{{3, 4}, {20, 20}, {39, 0}, {25, 33}};
  for (const CellIndex& c : obstacles) map.set_occupied(c, true, &flipped);
  entered.clear();
  map.move_to({15, 10}, &flipped, &entered);
  EXPECT_EQ(entered.size(), 1600u - 25u * 30u);
  EXPECT_FALSE(map.window().contains({3, 4}));
  EXPECT_TRUE(map.occupied({20, 20}));  // stayed, and is where it was
  EXPECT_TRUE(map.occupied({25, 33}));
  EXPECT_FALSE(map.occupied({39, 0}));  // left the window
  for (const CellIndex& c : entered) EXPECT_FALSE(map.occupied(c));
  // Back again: what left was forgotten, what stayed is still there.
  map.move_to({0, 0}, &flipped, &entered);
  EXPECT_FALSE(map.occupied({3, 4}));
  EXPECT_TRUE(map.occupied({20, 20}));
  EXPECT_TRUE(map.occupied({25, 33}));
}

TEST(LocalObstacleMap, InflationBlocksADiskAndMovesWithTheWindow) {
  LocalObstacleMap map(60, 0.05, InflationProfile::blocking(0.15));  // 3 cells
  std::vector<CellIndex> flipped, entered;
  map.move_to({0, 0}, &flipped, &entered);
  flipped.clear();
  map.set_occupied({30, 30}, true, &flipped);
  EXPECT_EQ(flipped.size(), 29u);  // cells within 3 cells of the centre
  EXPECT_TRUE(map.blocked({33, 30}));
  EXPECT_FALSE(map.blocked({34, 30}));
  EXPECT_FALSE(map.blocked({33, 33}));
  flipped.clear();
  map.move_to({28, 0}, &flipped, &entered);  // the obstacle stays, its disk is cut
  EXPECT_TRUE(map.blocked({30, 30}));
  EXPECT_TRUE(map.blocked({28, 30}));
  map.move_to({31, 0}, &flipped, &entered);  // the obstacle leaves: its disk is gone
  EXPECT_FALSE(map.blocked({31, 30}));
  EXPECT_FALSE(map.blocked({33, 30}));
}

TEST(LocalObstacleMap, ScanMarksReturnsAndClearsTheCellsItsBeamsCross) {
  LocalObstacleMap map(160, 0.05, InflationProfile::blocking(0.0));
  std::vector<CellIndex> flipped, entered;
  map.move_to(map.window().min_cell_centred_on({0.0, 0.0}), &flipped, &entered);
  map.set_occupied(map.window().cell_of({1.0, 0.0}), true, &flipped);  // an obstacle that left
  // A wall through the middle of a column of cells, so its returns fall inside it.
  const harness::SegmentWorld world({{{2.025, -3.0}, {2.025, 3.0}}});
  map.integrate(world.scan(Pose2{}, harness::LaserSpec{}, 0.0), Pose2{}, &flipped);
  EXPECT_FALSE(map.occupied(map.window().cell_of({1.0, 0.0})));
  EXPECT_TRUE(map.occupied(map.window().cell_of({2.025, 0.0})));
  EXPECT_TRUE(map.occupied(map.window().cell_of({2.025, 1.0})));
  EXPECT_FALSE(map.occupied(map.window().cell_of({1.5, 1.0})));
}

}  // namespace
}  // namespace formation
