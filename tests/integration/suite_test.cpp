// The generated suite: cases are drawn from the seed alone, fit their maps, replay from the
// files written for them, and the summary counts what the cases did.
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/run/experiment_runner.h"
#include "harness/scenario/load_scenario.h"
#include "harness/suite/suite.h"

namespace harness {
namespace {

TEST(SuiteCases, AreDrawnFromTheSeedAloneAndFitTheirMaps) {
  std::set<std::string> kinds, shapes;
  for (std::size_t k = 0; k < 12; ++k) {
    const SuiteCase a = draw_suite_case(7, k), b = draw_suite_case(7, k);
    EXPECT_EQ(a.formation_yaml, b.formation_yaml);
    EXPECT_EQ(a.scenario.world_map.cells, b.scenario.world_map.cells);
    EXPECT_EQ(a.scenario.T_world_leader_start.translation_m, b.scenario.T_world_leader_start.translation_m);
    EXPECT_EQ(a.scenario.goal_world_m, b.scenario.goal_world_m);
    EXPECT_EQ(a.scenario.seed, b.scenario.seed);
    EXPECT_NO_THROW(check_scenario_geometry(a.scenario)) << k;
    EXPECT_GE((a.scenario.goal_world_m - a.scenario.T_world_leader_start.translation_m).norm(), 12.0 - 0.02) << k;
    EXPECT_GE(a.robots, 2);
    EXPECT_LE(a.robots, 8);
    EXPECT_GE(a.spacing_m, 0.8);
    EXPECT_LE(a.spacing_m, 2.5);
    EXPECT_GE(a.scenario.duration_s, 60.0);
    kinds.insert(to_string(a.map_kind));
    shapes.insert(to_string(a.shape));
  }
  EXPECT_GE(kinds.size(), 3u);
  EXPECT_GE(shapes.size(), 3u);
  EXPECT_NE(draw_suite_case(7, 0).scenario.world_map.cells, draw_suite_case(8, 0).scenario.world_map.cells);
}

TEST(SuiteCases, ReplayFromTheFilesWrittenForThem) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("formation_suite_" + std::to_string(::getpid()))).string();
  SuiteCase c = draw_suite_case(3, 1);
  c.scenario.duration_s = 20.0;  // the replay is compared step for step; a prefix shows it
  write_suite_case(c, dir);
  Scenario replay = load_scenario(dir + "/scenario.yaml");
  EXPECT_EQ(replay.world_map.cells, c.scenario.world_map.cells);
  EXPECT_EQ(replay.T_world_leader_start.heading_rad, c.scenario.T_world_leader_start.heading_rad);
  EXPECT_EQ(replay.duration_s, c.scenario.duration_s);
  EXPECT_EQ(replay.people.size(), c.scenario.people.size());
  const RunResult a = run_scenario(c.scenario), b = run_scenario(replay);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    ASSERT_EQ(a.trajectory[k].pose.translation_m, b.trajectory[k].pose.translation_m) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(Suite, SummaryCountsEveryCaseOnceByShapeRobotCountAndMap) {
  const SuiteResult result = run_suite(1, 2, 2);
  ASSERT_EQ(result.cases.size(), 2u);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("formation_suite_summary_" + std::to_string(::getpid()))).string();
  write_suite_outputs(result, dir);
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["runs"], 2);
  EXPECT_EQ(summary["successes"].get<int>() + summary["collisions"].get<int>() + summary["graceful_stops"].get<int>() +
                summary["timeouts"].get<int>(),
            2);
  for (const char* rows : {"by_shape", "by_robot_count", "by_map"}) {
    int runs = 0;
    for (const auto& row : summary[rows]) runs += row["runs"].get<int>();
    EXPECT_EQ(runs, 2) << rows;
  }
  std::size_t failures = 0;
  for (const SuiteCaseResult& r : result.cases) {
    EXPECT_EQ(r.index, &r - result.cases.data());
    if (r.outcome == RunOutcome::kSuccess) {
      EXPECT_GT(r.time_to_goal_s, 0.0);
    } else {
      ++failures;
      EXPECT_TRUE(std::filesystem::exists(dir + "/cases/" + std::to_string(r.index) + "/scenario.yaml"));
    }
    if (r.leader_alone_time_s < 0.0) {
      EXPECT_EQ(r.efficiency, -1.0);
    }
  }
  EXPECT_EQ(summary["failures"].size(), failures);
  // The same seed gives the same cases, whatever the number of threads.
  const SuiteResult again = run_suite(1, 2, 1);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(again.cases[k].outcome, result.cases[k].outcome);
    EXPECT_EQ(again.cases[k].time_to_goal_s, result.cases[k].time_to_goal_s);
    EXPECT_EQ(again.cases[k].min_clearance_m, result.cases[k].min_clearance_m);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace harness
