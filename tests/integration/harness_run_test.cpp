// The harness end to end: a run of the default scenario is collision-free, reaches the
// goal and is reproducible from its seed; a leader driven straight into a wall is caught.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "harness/run/experiment_runner.h"
#include "harness/run/run_outputs.h"
#include "harness/scenario/load_scenario.h"
#include "harness/verify/collision_world.h"
#include "two_robot_column.h"

namespace harness {
namespace {

const std::string kDefault = std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.scenario.yaml";

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(HarnessRun, DefaultScenarioIsCollisionFreeAndReachesTheGoal) {
  const Scenario scenario = load_scenario(kDefault);
  const RunResult r = run_scenario(scenario);
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
  EXPECT_TRUE(r.goal_reached) << formation::to_string(r.leader_status);
  EXPECT_GT(r.min_clearance_m, 0.0);
  EXPECT_GT(r.min_inter_robot_distance_m, 0.0);
  EXPECT_LT(r.formation_error_final_m, 0.18);  // shape back within 10 % of the 1.8 m rest width
  ASSERT_EQ(r.robots.size(), 3u);
  for (const RobotFigures& f : r.robots) {
    EXPECT_GT(f.path_length_m, 20.0);
    EXPECT_LE(f.max_v_mps, scenario.formation.robot.limits.max_forward_mps + 1e-12);
  }
  EXPECT_EQ(r.trajectory.size(), 3u * r.control_cycles);
}

// One robot model: the footprint the formation config gives is the one the run simulates
// and verifies, as it is the one the governor keeps clear.
TEST(HarnessRun, TheVerifierChecksTheFormationConfigsFootprint) {
  Scenario scenario = load_scenario(kDefault);
  scenario.duration_s = 3.0;
  scenario.formation.robot.footprint = {0.8, 0.6};
  const RunResult r = run_scenario(scenario);
  const CollisionWorld walls(scenario.world_map, 1.0);
  std::size_t checked = 0;
  for (const TrajectorySample& sample : r.trajectory) {
    // The first cycle comes before any measured step; every later record, the run's last
    // one too, is measured exactly.
    if (sample.time_s < 0.05) continue;
    EXPECT_NEAR(sample.clearance_m, walls.clearance_m(place({0.8, 0.6}, sample.pose)), 1e-9) << sample.time_s;
    EXPECT_GT(std::abs(sample.clearance_m - walls.clearance_m(place({0.51, 0.50}, sample.pose))), 0.04);
    ++checked;
  }
  EXPECT_GT(checked, 50u);
}

TEST(HarnessRun, SameSeedGivesTheSameTrajectoryFileByteForByte) {
  Scenario scenario = load_scenario(kDefault);
  scenario.duration_s = 25.0;  // through the taper into the narrow part
  const std::string dir = (std::filesystem::temp_directory_path() / ("formation_run_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  const auto& names = scenario.formation.formation.robot_names;
  write_trajectory_csv(run_scenario(scenario), names, dir + "/a.csv");
  write_trajectory_csv(run_scenario(scenario), names, dir + "/b.csv");
  scenario.seed = 2;
  write_trajectory_csv(run_scenario(scenario), names, dir + "/c.csv");
  EXPECT_EQ(file_text(dir + "/a.csv"), file_text(dir + "/b.csv"));
  EXPECT_NE(file_text(dir + "/a.csv"), file_text(dir + "/c.csv"));
  std::filesystem::remove_all(dir);
}

TEST(HarnessRun, LeaderDrivenIntoAWallIsCaught) {
  Scenario scenario = load_scenario(kDefault);
  // A straight-line attraction knows nothing of walls: aimed past the narrowing's wall,
  // the leader drives into it once the braking-distance limit is off.
  scenario.leader_planner = LeaderPlanner::kStraightLine;
  scenario.goal_world_m = {12.0, 2.5};  // beyond the wall, still inside the map
  scenario.formation.controller.governor.braking_limit.enabled = false;
  const RunResult r = run_scenario(scenario);
  EXPECT_FALSE(r.collision_free);
  EXPECT_NE(r.collision_description.find("leader"), std::string::npos) << r.collision_description;
  EXPECT_EQ(r.min_clearance_m, 0.0);
  // The contact is placed where the leader stopped, at the step the run stopped on.
  EXPECT_DOUBLE_EQ(r.collision_time_s, r.sim_time_s);
  const auto leader_last = std::find_if(r.trajectory.rbegin(), r.trajectory.rend(),
                                        [&](const TrajectorySample& s) { return s.robot == scenario.formation.formation.leader; });
  ASSERT_NE(leader_last, r.trajectory.rend());
  EXPECT_EQ(leader_last->time_s, r.sim_time_s);
  EXPECT_LT((r.collision_where_m - leader_last->pose.translation_m).norm(), 1e-9);
  // With the limit, the leader's own scan stops it short of the wall.
  scenario.formation.controller.governor.braking_limit.enabled = true;
  const RunResult braked = run_scenario(scenario);
  ASSERT_TRUE(braked.verified);
  EXPECT_TRUE(braked.collision_free) << braked.collision_description;
  EXPECT_GT(braked.min_clearance_m, 0.0);
}

// A cross wall at x = 12 m, two cells thick, on each of `maps`, with one door of `door_m`
// centred at y = `door_centre_y_m`.
void wall_with_a_door(std::initializer_list<formation::OccupancyMap*> maps, double door_m, double door_centre_y_m) {
  for (formation::OccupancyMap* map : maps) {
    const formation::GridGeometry& g = map->geometry;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const Eigen::Vector2d p = g.centre_of({x, y});
        if (p.x() > 12.0 && p.x() < 12.0 + 2.0 * g.resolution_m && std::abs(p.y() - door_centre_y_m) > 0.5 * door_m) {
          map->cells[g.linear({x, y})] = formation::CellOccupancy::kOccupied;
        }
      }
    }
  }
}

// A leader whose map closes the corridor, but for a gap narrower than its planner's
// inflation, stops at once, and the run says where the way is closed and how wide it is.
TEST(HarnessRun, AGoalBeyondAClosedGapIsDiagnosedInTheMetrics) {
  Scenario scenario = load_scenario(kDefault);
  const formation::GridGeometry& g = scenario.leader_map.geometry;
  // On the leader's map alone, a 0.6 m gap at y = 0.
  wall_with_a_door({&scenario.leader_map}, 0.6, 0.0);
  const RunResult r = run_scenario(scenario);
  EXPECT_EQ(r.leader_status, formation::AttractionStatus::kGoalUnreachable);
  ASSERT_TRUE(r.leader_blockage);
  EXPECT_TRUE(r.leader_blockage->blocks_plan);
  EXPECT_NEAR(r.leader_blockage->where_world_m.x(), 12.05, 0.1);
  EXPECT_NEAR(r.leader_blockage->where_world_m.y(), 0.0, 0.3);
  EXPECT_NEAR(r.leader_blockage->gap_width_m, 0.6, g.resolution_m + 1e-9);

  const std::string path = ::testing::TempDir() + "/blocked_metrics_" + std::to_string(::getpid()) + ".json";
  write_metrics_json(r, path);
  const std::string json = file_text(path);
  EXPECT_NE(json.find("\"planner_blockage\""), std::string::npos);
  EXPECT_NE(json.find("\"kind\": \"narrow_gap\""), std::string::npos) << json;
  EXPECT_NE(json.find("the way is closed by a gap"), std::string::npos) << json;
}

// The leader plans through any gap its footprint fits through with the planner's margin
// (a Pioneer 0.50 m wide, a 0.9 m door), and the column passes it without a contact.
TEST(HarnessRun, AColumnPassesANineDecimetreDoor) {
  Scenario scenario = load_scenario(kDefault);
  wall_with_a_door({&scenario.world_map, &scenario.leader_map}, 0.9, 0.3);
  scenario.formation = formation::testing::two_robot_column();
  const RunResult r = run_scenario(scenario);
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
  EXPECT_TRUE(r.goal_reached) << formation::to_string(r.leader_status);
  EXPECT_FALSE(r.leader_blockage);
}

// A gap narrower than the footprint stays closed to the planner.
TEST(HarnessRun, AGapNarrowerThanTheFootprintStaysClosed) {
  Scenario scenario = load_scenario(kDefault);
  wall_with_a_door({&scenario.world_map, &scenario.leader_map}, 0.45, 0.3);
  ASSERT_LT(0.45, scenario.formation.robot.footprint.width_m);
  const RunResult r = run_scenario(scenario);
  EXPECT_EQ(r.leader_status, formation::AttractionStatus::kGoalUnreachable);
  ASSERT_TRUE(r.leader_blockage);
  EXPECT_TRUE(r.leader_blockage->blocks_plan);
  EXPECT_TRUE(r.collision_free) << r.collision_description;
}

TEST(HarnessRun, ARunThatReachesItsGoalHasNoBlockage) {
  Scenario scenario = load_scenario(kDefault);
  scenario.duration_s = 2.0;
  const RunResult r = run_scenario(scenario);
  EXPECT_FALSE(r.leader_blockage);
}

}  // namespace
}  // namespace harness
