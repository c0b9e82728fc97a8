// Where a way is narrowest, and whether it is closed: the diagnosis agrees with E* on
// whether a path exists, on many random maps, and finds the door that closes a way.
#include "formation/planning/blockage_diagnosis.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "formation/planning/estar_planner.h"
#include "formation/planning/global_obstacle_map.h"
#include "formation/planning/planner_reactor.h"

namespace formation {
namespace {

GridGeometry grid(int width, int height, double resolution_m) {
  GridGeometry g;
  g.resolution_m = resolution_m;
  g.width = width;
  g.height = height;
  return g;
}

// Two rooms, 8 m x 6 m each at 0.05 m, joined by a door `door_cells` wide in a wall of
// four cells at x = 8 m; the door starts `offset_cells` above y = 2.5 m.
OccupancyGrid two_rooms(int door_cells, int offset_cells = 0) {
  OccupancyGrid map(grid(320, 120, 0.05));
  const GridGeometry& g = map.geometry();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const bool border = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      const bool wall = x >= 160 && x < 164 && !(y >= 50 + offset_cells && y < 50 + offset_cells + door_cells);
      if (border || wall) map.set_occupied({x, y}, true);
    }
  }
  return map;
}

bool estar_finds_a_path(const OccupancyGrid& map, double radius_m, const Eigen::Vector2d& start,
                        const Eigen::Vector2d& goal) {
  GlobalObstacleMap global(map, InflationProfile::blocking(radius_m));
  EStarPlanner estar(map.geometry(), EStarOptions{});
  for (const CellIndex& c : global.costed_cells()) estar.set_cost(c, global.cost(c));
  estar.set_goal(goal);
  estar.repair_until(start);
  return !estar.extract_path(start).empty();
}

PlanBlockage diagnose(const OccupancyGrid& map, double radius_m, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& goal) {
  return find_plan_blockage(map.geometry(), GlobalObstacleMap(map, InflationProfile::blocking(radius_m)).obstacle_mask(), start, goal, radius_m);
}

TEST(PlanBlockage, ADoorNarrowerThanTheInflationClosesTheWayAndIsNamed) {
  const Eigen::Vector2d start(4.0, 3.0), goal(12.0, 3.0);
  for (int door_cells = 10; door_cells <= 24; ++door_cells) {
    for (int offset = 0; offset < 2; ++offset) {
      const OccupancyGrid map = two_rooms(door_cells, offset);
      const PlanBlockage b = diagnose(map, 0.45, start, goal);
      const double door_m = 0.05 * door_cells;
      SCOPED_TRACE("door " + std::to_string(door_m) + " m, offset " + std::to_string(offset));
      EXPECT_EQ(b.kind, PlanBlockage::Kind::kNarrowGap);
      // The narrowest place is the door: in the wall, and its width within a cell.
      EXPECT_GE(b.where_world_m.x(), 8.0);
      EXPECT_LE(b.where_world_m.x(), 8.2);
      EXPECT_NEAR(b.gap_width_m, door_m, 0.05 + 1e-9);
      // Closed exactly when E* finds no path.
      EXPECT_EQ(b.blocks_plan, !estar_finds_a_path(map, 0.45, start, goal));
      if (door_m >= b.needed_width_m) {
        EXPECT_FALSE(b.blocks_plan);
      }
      if (door_m < 2.0 * 0.45 - 0.05) {
        EXPECT_TRUE(b.blocks_plan);
      }
    }
  }
}

TEST(PlanBlockage, AgreesWithEStarOnRandomMaps) {
  std::mt19937 rng(7);
  int closed = 0, open = 0;
  for (int trial = 0; trial < 300; ++trial) {
    OccupancyGrid map(grid(60, 60, 0.1));
    std::uniform_int_distribution<int> cell(0, 59), size(1, 6);
    std::uniform_real_distribution<double> radius(0.1, 0.4);
    for (int k = 0; k < 60; ++k) {
      const int x0 = cell(rng), y0 = cell(rng), w = size(rng), h = size(rng);
      for (int y = y0; y < std::min(60, y0 + h); ++y) {
        for (int x = x0; x < std::min(60, x0 + w); ++x) map.set_occupied({x, y}, true);
      }
    }
    const double r = radius(rng);
    // E* seeds the cells near the goal that see it over quarter-cell samples, which can
    // slip between two blocked cells that touch at a corner; the diagnosis, as E*'s
    // propagation, joins edge-sharing cells only. So the goal gets free ground around it,
    // as far as E*'s seeds and the inflation reach.
    const CellIndex goal_cell{cell(rng), cell(rng)};
    for (int dy = -12; dy <= 12; ++dy) {
      for (int dx = -12; dx <= 12; ++dx) {
        const CellIndex c{goal_cell.x + dx, goal_cell.y + dy};
        if (map.geometry().contains(c)) map.set_occupied(c, false);
      }
    }
    GlobalObstacleMap global(map, InflationProfile::blocking(r));
    std::vector<CellIndex> free;
    for (int y = 0; y < 60; ++y) {
      for (int x = 0; x < 60; ++x) {
        if (!global.blocked({x, y})) free.push_back({x, y});
      }
    }
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    const Eigen::Vector2d start = map.geometry().centre_of(free[pick(rng)]);
    const Eigen::Vector2d goal = map.geometry().centre_of(goal_cell);
    const PlanBlockage b = diagnose(map, r, start, goal);
    const bool path = estar_finds_a_path(map, r, start, goal);
    EXPECT_EQ(b.blocks_plan, !path) << "trial " << trial << ", " << describe(b);
    (path ? open : closed) += 1;
  }
  // Both answers were tried, many times.
  EXPECT_GT(closed, 30) << open << " open";
  EXPECT_GT(open, 30) << closed << " closed";
}

TEST(PlanBlockage, AGoalWalledOffIsReportedWithItsRegion) {
  OccupancyGrid map = two_rooms(0);  // no door
  const PlanBlockage b = diagnose(map, 0.45, {4.0, 3.0}, {13.0, 3.0});
  EXPECT_EQ(b.kind, PlanBlockage::Kind::kGoalEnclosed);
  EXPECT_TRUE(b.blocks_plan);
  // The right room: from the wall to the border, inside the grid's edge cells.
  EXPECT_NEAR(b.region_min_world_m.x(), 8.2, 1e-9);
  EXPECT_NEAR(b.region_max_world_m.x(), 15.95, 1e-9);
  EXPECT_NEAR(b.region_min_world_m.y(), 0.05, 1e-9);
  EXPECT_NEAR(b.region_max_world_m.y(), 5.95, 1e-9);
  EXPECT_NE(describe(b).find("goal lies in a region walled off"), std::string::npos) << describe(b);
}

TEST(PlanBlockage, ThePlannerReactorDiagnosesItsOwnMap) {
  const OccupancyGrid map = two_rooms(12);  // 0.6 m: closed to a 0.30 m lethal radius
  PlannerReactorOptions options;
  const Footprint footprint = RobotModel{}.footprint;
  PlannerReactor planner(map, options, footprint);
  planner.set_goal({12.0, 3.0});
  const std::optional<PlanBlockage> b = planner.diagnose_blockage({4.0, 3.0});
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->blocks_plan);
  EXPECT_NEAR(b->inflation_radius_m, options.global_inflation.profile(footprint).lethal_radius_m, 1e-12);
  EXPECT_NEAR(b->where_world_m.x(), 8.1, 0.1);
  EXPECT_NEAR(b->gap_width_m, 0.6, 0.05 + 1e-9);
  EXPECT_NE(describe(*b).find("the way is closed by a gap about"), std::string::npos) << describe(*b);
}

}  // namespace
}  // namespace formation
