// Quick mode: generated formations have the shapes and links documented, and quick
// scenarios are validated against the map like scenario files.
#include "harness/scenario/quick_scenario.h"

#include <cmath>

#include <gtest/gtest.h>

#include "harness/scenario/time_budget.h"

namespace harness {
namespace {

using V = Eigen::Vector2d;

TEST(QuickFormation, ShapesAreWhereTheDocumentationPutsThem) {
  const auto shape = [](QuickShape s, int n) { return quick_formation(s, n, 2.0).shape_offsets_leader_m; };
  EXPECT_EQ(shape(QuickShape::kLine, 3), (std::vector<V>{{0, 0}, {0, 2}, {0, -2}}));
  EXPECT_EQ(shape(QuickShape::kColumn, 3), (std::vector<V>{{0, 0}, {-2, 0}, {-4, 0}}));
  EXPECT_EQ(shape(QuickShape::kWedge, 5), (std::vector<V>{{0, 0}, {-2, 2}, {-2, -2}, {-4, 4}, {-4, -4}}));
  // Triangle: rows of 2, 3, ... behind the leader, centred.
  EXPECT_EQ(shape(QuickShape::kTriangle, 6), (std::vector<V>{{0, 0}, {-2, 1}, {-2, -1}, {-4, 2}, {-4, 0}, {-4, -2}}));
  // Diamond: rows of two, one, two, ...; four robots make a diamond.
  EXPECT_EQ(shape(QuickShape::kDiamond, 6), (std::vector<V>{{0, 0}, {-2, 2}, {-2, -2}, {-4, 0}, {-6, 2}, {-6, -2}}));
}

TEST(QuickFormation, LinksJoinEveryFollowerToTheLeaderAndItsPredecessor) {
  const formation::FormationConfig c = quick_formation(QuickShape::kColumn, 4, 1.5);
  EXPECT_EQ(c.formation.robot_names, (std::vector<std::string>{"leader", "follower1", "follower2", "follower3"}));
  EXPECT_EQ(c.formation.linear_links.size(), 3u + 2u);
  EXPECT_EQ(c.formation.torsional_links.size(), 3u);
  EXPECT_NEAR(c.formation.linear_links[0].rest_distance_m, 1.5, 1e-12);
}

TEST(QuickFormation, BadCountsAreRejectedByTheConfigValidation) {
  EXPECT_THROW(quick_formation(QuickShape::kLine, 1, 1.0), formation::ConfigError);
  EXPECT_THROW(quick_formation(QuickShape::kLine, 3, 0.0), formation::ConfigError);  // robots on each other
}

TEST(QuickScenario, IsCheckedAgainstTheMap) {
  const std::string map = std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.yaml";
  const Scenario s = quick_scenario(map, {0.0, 0.0, 0.0}, {25.0, 0.0}, QuickShape::kWedge, 3, 1.2);
  EXPECT_EQ(s.formation.formation.robot_count(), 3u);
  EXPECT_EQ(s.goal_world_m, V(25.0, 0.0));
  EXPECT_THROW(quick_scenario(map, {0.0, 1.9, 0.0}, {25.0, 0.0}, QuickShape::kWedge, 3, 1.2), formation::ConfigError);
  EXPECT_THROW(quick_scenario(map, {0.0, 0.0, 0.0}, {12.0, 1.5}, QuickShape::kWedge, 3, 1.2), formation::ConfigError);
}

// The budget follows the map: twice the leader's first E* path at 0.3 m/s, at least 60 s.
// Down the 25 m corridor the path is the corridor's length, give or take its cells.
TEST(QuickScenario, ItsBudgetComesFromTheLeadersFirstPlan) {
  const std::string map = std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.yaml";
  const Scenario far = quick_scenario(map, {0.0, 0.0, 0.0}, {25.0, 0.0}, QuickShape::kWedge, 3, 1.2);
  const TimeBudget budget = time_budget(far.leader_map, far.formation.planner, far.formation.robot.footprint, {0.0, 0.0}, {25.0, 0.0});
  ASSERT_TRUE(budget.path_length_m.has_value());
  EXPECT_NEAR(*budget.path_length_m, 25.0, 1.0);
  EXPECT_NEAR(budget.duration_s, 2.0 * *budget.path_length_m / 0.3, 1e-9);
  EXPECT_EQ(far.duration_s, std::ceil(budget.duration_s));
  const Scenario near = quick_scenario(map, {0.0, 0.0, 0.0}, {5.0, 0.0}, QuickShape::kWedge, 3, 1.2);
  EXPECT_EQ(near.duration_s, 60.0);  // the floor
}

}  // namespace
}  // namespace harness
