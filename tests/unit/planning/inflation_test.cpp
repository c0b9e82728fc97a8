// Inflation: the profile's closed form, the counted field against a recount from scratch
// (also across a rolling window's moves), and E* keeping to the middle of a door it plans
// through while a gap narrower than the footprint stays closed.
#include "formation/planning/inflation.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "formation/planning/estar_planner.h"
#include "formation/planning/global_obstacle_map.h"
#include "formation/planning/local_obstacle_map.h"
#include "formation/planning/planner_reactor_options.h"
#include "formation/robot/robot_model.h"

namespace formation {
namespace {

const InflationProfile kProfile{0.30, 0.80, 2.0, 6.0};

TEST(InflationProfile, BlocksWithinTheLethalRadiusAndDecaysToOneBeyondTheCostRadius) {
  EXPECT_EQ(kProfile.cost_at(0.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(kProfile.cost_at(0.30), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(kProfile.cost_at(0.30 + 1e-9), 3.0, 1e-6);
  EXPECT_NEAR(kProfile.cost_at(0.50), 1.0 + 2.0 * std::exp(-6.0 * 0.2), 1e-12);
  EXPECT_NEAR(kProfile.cost_at(0.80), 1.0 + 2.0 * std::exp(-6.0 * 0.5), 1e-12);
  EXPECT_EQ(kProfile.cost_at(0.81), 1.0);
  EXPECT_EQ(InflationProfile::blocking(0.3).cost_at(0.31), 1.0);
}

TEST(PlannerInflationOptions, TheLethalRadiusIsTheFootprintsInscribedRadiusPlusTheMargin) {
  const Footprint footprint = RobotModel{}.footprint;
  PlannerInflationOptions options;
  options.lethal_margin_m = 0.07;
  EXPECT_NEAR(options.profile(footprint).lethal_radius_m, footprint.inscribed_radius_m() + 0.07, 1e-12);
}

// Around one obstacle cell: blocked exactly within the lethal radius, and elsewhere a cost
// never below the profile's at the cell's own distance, not rising with distance, 1 beyond
// the cost radius; removing the cell leaves every cost at 1.
TEST(InflatedObstacles, OneObstacleCellCostsItsDiskByTheProfile) {
  GridGeometry g;
  g.resolution_m = 0.05;
  g.width = g.height = 60;
  InflatedObstacles inflated(OccupancyGrid(g), kProfile);
  std::vector<CellIndex> changed;
  const CellIndex o{30, 30};
  inflated.set_occupied(o, true, &changed);
  std::size_t costed = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double d = g.resolution_m * std::hypot(x - o.x, y - o.y);
      const double cost = inflated.cost({x, y});
      EXPECT_EQ(inflated.blocked({x, y}), within_inflation(d / g.resolution_m, 0.30 / g.resolution_m));
      if (inflated.blocked({x, y})) continue;
      EXPECT_GE(cost, kProfile.cost_at(d) - 1e-12) << x << "," << y;
      if (d > 0.80 + 1e-6) EXPECT_EQ(cost, 1.0);
      if (cost != 1.0) ++costed;
      // One cell farther out along x costs no more.
      if (x + 1 < g.width && x >= o.x) EXPECT_LE(inflated.cost({x + 1, y}), cost);
    }
  }
  EXPECT_EQ(changed.size(), costed + [&] {
    std::size_t blocked = 0;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) blocked += inflated.blocked({x, y});
    return blocked;
  }());
  changed.clear();
  inflated.set_occupied(o, false, &changed);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) EXPECT_EQ(inflated.cost({x, y}), 1.0);
  }
}

// Obstacles added and removed and the window moved back and forth at random: every cell's
// cost is what a map built afresh from the cells occupied now gives. (A cell that entered
// beside an obstacle that stayed once missed its inflation, and later underflowed.)
TEST(LocalObstacleMap, CostsAfterRandomChangesAndMovesEqualAFreshMap) {
  std::mt19937 rng(7);
  const int size = 60;
  LocalObstacleMap map(size, 0.05, kProfile);
  std::vector<CellIndex> changed, entered;
  CellIndex min{0, 0};
  map.move_to(min, &changed, &entered);
  for (int round = 0; round < 40; ++round) {
    std::uniform_int_distribution<int> cell(0, size - 1);
    for (int k = 0; k < 30; ++k) {
      const CellIndex c{min.x + cell(rng), min.y + cell(rng)};
      map.set_occupied(c, std::uniform_int_distribution<int>(0, 3)(rng) != 0, &changed);
    }
    std::uniform_int_distribution<int> step(-15, 15);
    min = {min.x + step(rng), min.y + step(rng)};
    map.move_to(min, &changed, &entered);

    LocalObstacleMap fresh(size, 0.05, kProfile);
    fresh.move_to(min, &changed, &entered);
    for (int y = min.y; y < min.y + size; ++y) {
      for (int x = min.x; x < min.x + size; ++x) {
        if (map.occupied({x, y})) fresh.set_occupied({x, y}, true, &changed);
      }
    }
    for (int y = min.y; y < min.y + size; ++y) {
      for (int x = min.x; x < min.x + size; ++x) {
        ASSERT_EQ(map.cost({x, y}), fresh.cost({x, y})) << "round " << round << " at " << x << "," << y;
      }
    }
  }
}

// A prior map's obstacles, given at once as fixed ones, cost every cell what the same
// obstacles counted one by one do, and obstacles added and removed at random among them
// report the same cells changed, in the same order; a fixed cell cannot be cleared.
TEST(InflatedObstacles, FixedObstaclesCostWhatTheSameObstaclesCountedDo) {
  std::mt19937 rng(11);
  GridGeometry g;
  g.resolution_m = 0.05;
  g.width = 70;
  g.height = 50;
  OccupancyGrid prior(g);
  std::bernoulli_distribution wall(0.05);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) prior.set_occupied({x, y}, wall(rng) || x == 20);
  }
  InflatedObstacles fixed(prior, kProfile);
  InflatedObstacles counted(OccupancyGrid(g), kProfile);
  std::vector<CellIndex> changed_fixed, changed_counted;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (prior.occupied({x, y})) counted.set_occupied({x, y}, true, &changed_counted);
    }
  }
  std::uniform_int_distribution<int> column(0, g.width - 1), row(0, g.height - 1);
  for (int change = 0; change < 400; ++change) {
    const CellIndex c{column(rng), row(rng)};
    if (prior.occupied(c)) {
      changed_fixed.clear();
      fixed.set_occupied(c, false, &changed_fixed);
      EXPECT_TRUE(changed_fixed.empty());
      EXPECT_TRUE(fixed.occupied(c));
      continue;
    }
    const bool occupied = std::bernoulli_distribution(0.6)(rng);
    changed_fixed.clear();
    changed_counted.clear();
    fixed.set_occupied(c, occupied, &changed_fixed);
    counted.set_occupied(c, occupied, &changed_counted);
    ASSERT_EQ(changed_fixed, changed_counted) << "change " << change;
    if (change % 50 != 0) continue;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) ASSERT_EQ(fixed.cost({x, y}), counted.cost({x, y})) << x << "," << y;
    }
  }
}

// Two rooms joined by a door in a wall at x = 4 m, on 0.05 m cells; the door spans
// [door_low_y_m, door_low_y_m + door_m].
OccupancyGrid two_rooms(double door_low_y_m, double door_m) {
  GridGeometry g;
  g.resolution_m = 0.05;
  g.width = 160;
  g.height = 80;
  OccupancyGrid grid(g);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Eigen::Vector2d p = g.centre_of({x, y});
      const bool wall = p.x() > 4.0 && p.x() < 4.1 && !(p.y() > door_low_y_m && p.y() < door_low_y_m + door_m);
      const bool border = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      if (wall || border) grid.set_occupied({x, y}, true);
    }
  }
  return grid;
}

// E* on the leader's global map as the planner-reactor builds it, from (1, 1) to (7, 1):
// the path, or an empty one.
std::vector<Eigen::Vector2d> plan(const OccupancyGrid& grid, const PlannerInflationOptions& inflation) {
  const GlobalObstacleMap map(grid, inflation.profile(RobotModel{}.footprint));
  EStarPlanner estar(grid.geometry(), EStarOptions{});
  for (const CellIndex& c : map.costed_cells()) estar.set_cost(c, map.cost(c));
  estar.set_goal({7.0, 1.0});
  estar.repair_until({1.0, 1.0});
  return estar.extract_path({1.0, 1.0});
}

// Where the path crosses the wall's middle, y [m].
double crossing_y_m(const std::vector<Eigen::Vector2d>& path) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (path[k - 1].x() < 4.05 && path[k].x() >= 4.05) return path[k].y();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(GlobalInflation, ANineDecimetreDoorIsOpenAndAGapNarrowerThanTheFootprintIsClosed) {
  const PlannerInflationOptions defaults;
  EXPECT_FALSE(plan(two_rooms(1.5, 0.9), defaults).empty());
  EXPECT_TRUE(plan(two_rooms(1.5, 0.45), defaults).empty());
}

// The door's middle lies at y = 2.3 m, above the straight line at y = 1 m: without a cost the
// path hugs the door's lower jamb at the lethal radius; with it, it passes near the middle.
TEST(GlobalInflation, TheCostKeepsThePathToTheMiddleOfADoor) {
  const OccupancyGrid grid = two_rooms(1.5, 1.6);
  PlannerInflationOptions lethal_only;
  lethal_only.cost_scale = 0.0;
  const double hugging = crossing_y_m(plan(grid, lethal_only));
  const double central = crossing_y_m(plan(grid, PlannerInflationOptions{}));
  EXPECT_LT(hugging, 1.5 + 0.30 + 0.15);
  EXPECT_NEAR(central, 2.3, 0.25);
}

}  // namespace
}  // namespace formation
