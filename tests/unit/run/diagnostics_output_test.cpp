// diagnostics.jsonl: recording it never changes a run; it holds one record per robot and
// control cycle that ran, with what the controller used, and the same run writes the same file.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/run/diagnostics_output.h"
#include "harness/run/experiment_runner.h"
#include "harness/run/run_outputs.h"
#include "harness/scenario/load_scenario.h"

namespace harness {
namespace {

const std::string kDefault = std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.scenario.yaml";

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class DiagnosticsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("formation_diagnostics_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    scenario_ = load_scenario(kDefault);
    scenario_.duration_s = 30.0;  // into the narrow part, where the followers see both walls
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
  Scenario scenario_;
};

TEST_F(DiagnosticsFile, RecordingThemLeavesTheTrajectoryAsItIs) {
  const auto& names = scenario_.formation.formation.robot_names;
  const RunResult plain = run_scenario(scenario_);
  scenario_.record_diagnostics = true;
  const RunResult recorded = run_scenario(scenario_);
  EXPECT_TRUE(plain.robot_cycles.empty());
  EXPECT_FALSE(recorded.robot_cycles.empty());
  write_trajectory_csv(plain, names, path("plain.csv"));
  write_trajectory_csv(recorded, names, path("recorded.csv"));
  EXPECT_EQ(file_text(path("plain.csv")), file_text(path("recorded.csv")));
}

TEST_F(DiagnosticsFile, HoldsEveryCycleOfEveryRobotWithWhatItsControllerUsed) {
  scenario_.record_diagnostics = true;
  const RunResult r = run_scenario(scenario_);
  write_diagnostics_jsonl(scenario_, r, path("diagnostics.jsonl"));
  std::ifstream in(path("diagnostics.jsonl"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const nlohmann::json header = nlohmann::json::parse(line);
  EXPECT_EQ(header["record"], "header");
  EXPECT_EQ(header["format"], kDiagnosticsFormat);
  EXPECT_EQ(header["robots"].size(), 3u);
  EXPECT_EQ(header["leader"], "leader");
  EXPECT_DOUBLE_EQ(header["footprint_m"]["length"].get<double>(), scenario_.formation.robot.footprint.length_m);
  EXPECT_EQ(header["links"].size(), scenario_.formation.formation.linear_links.size());

  // trajectory.csv's force column is the recorded total force's magnitude, cycle by cycle.
  std::map<std::pair<long, std::string>, double> force_by_cycle;
  for (const TrajectorySample& s : r.trajectory) {
    force_by_cycle[{std::lround(s.time_s * 1000.0), header["robots"][s.robot].get<std::string>()}] = s.force_N;
  }
  std::size_t cycles = 0, plans = 0, with_returns = 0, with_segments = 0, bounded = 0;
  double last_t = -1.0;
  while (std::getline(in, line)) {
    const nlohmann::json record = nlohmann::json::parse(line);
    const double t = record["t"].get<double>();
    EXPECT_GE(t, last_t) << line.substr(0, 80);
    last_t = t;
    if (record["record"] == "plan") {
      ++plans;
      EXPECT_GE(record["path_world_m"].size(), 4u);
      EXPECT_EQ(record["path_world_m"].size() % 2, 0u);
      continue;
    }
    ASSERT_EQ(record["record"], "cycle");
    ++cycles;
    const auto& total = record["total_world_N"];
    const double magnitude = std::hypot(total[0].get<double>(), total[1].get<double>());
    EXPECT_NEAR(magnitude, force_by_cycle.at({std::lround(t * 1000.0), record["robot"].get<std::string>()}), 2e-3);
    const auto& returns = record["returns_robot_m"];
    EXPECT_EQ(returns.size() % 2, 0u);
    // Returns the controller kept lie inside its security distance.
    for (std::size_t k = 0; k + 1 < returns.size(); k += 2) {
      EXPECT_LE(std::hypot(returns[k].get<double>(), returns[k + 1].get<double>()),
                scenario_.formation.scan.security_distance_m + 1e-3);
    }
    // The braking limit's bounds: a length or angle, or null where nothing bounds them.
    for (const char* key : {"free_distance_ahead_m", "free_turn_left_rad", "free_turn_right_rad"}) {
      ASSERT_TRUE(record.contains(key)) << key;
      if (!record[key].is_null()) {
        EXPECT_GE(record[key].get<double>(), 0.0) << key;
      }
      bounded += record[key].is_null() ? 0 : 1;
    }
    ASSERT_TRUE(record.contains("sweep_limited"));
    EXPECT_TRUE(record["sweep_limited"] == 0 || record["sweep_limited"] == 1);
    with_returns += returns.empty() ? 0 : 1;
    with_segments += record["segments_robot_m"].empty() ? 0 : 1;
  }
  EXPECT_EQ(cycles, 3u * r.control_cycles);  // no timing faults: every controller ran every cycle
  EXPECT_EQ(plans, r.plans.size());
  EXPECT_GT(with_returns, cycles / 4);
  EXPECT_GT(with_segments, cycles / 4);
  EXPECT_GT(bounded, cycles / 4);  // in the narrowing, walls bound the way and the turns
}

TEST_F(DiagnosticsFile, TheSameRunWritesTheSameFile) {
  scenario_.duration_s = 10.0;
  scenario_.record_diagnostics = true;
  write_diagnostics_jsonl(scenario_, run_scenario(scenario_), path("a.jsonl"));
  write_diagnostics_jsonl(scenario_, run_scenario(scenario_), path("b.jsonl"));
  EXPECT_EQ(file_text(path("a.jsonl")), file_text(path("b.jsonl")));
  EXPECT_GT(file_text(path("a.jsonl")).size(), 1000u);
}

TEST_F(DiagnosticsFile, AMissedCycleLeavesNoRecordOfThatRobot) {
  scenario_.duration_s = 10.0;
  scenario_.record_diagnostics = true;
  scenario_.faults.timing.missed_cycle_probability = 0.2;
  const RunResult r = run_scenario(scenario_);
  EXPECT_LT(r.robot_cycles.size(), 3u * r.control_cycles * 9 / 10);
  EXPECT_GT(r.robot_cycles.size(), 3u * r.control_cycles * 6 / 10);
}

}  // namespace
}  // namespace harness
