// Sweep shards read back and merged: the merge of shards equals the one sweep over all
// their seeds, and shards that are not parts of one sweep are refused by name.
#include "harness/run/sweep_merge.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "formation/config/config_error.h"
#include "harness/run/sweep_identity.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

SweepHeader header(unsigned jobs) {
  SweepHeader h;
  h.scenario_name = "corridor";
  h.scenario_file = "/maps/corridor.scenario.yaml";
  h.inputs_fingerprint = "00000000000000aa";
  h.build_fingerprint = "00000000000000bb";
  h.faults_json = R"({"scan_drop":0.1,"radio_loss":0.0})";
  h.replay_command = "formation-harness run /maps/corridor.scenario.yaml --seed SEED --out DIR --scan-drop 0.1";
  h.jobs = jobs;
  return h;
}

// Seeds first..first+count-1 with every outcome, awkward numbers and a detail per failure.
SweepResult runs(std::uint64_t first, std::size_t count) {
  SweepResult r;
  for (std::size_t k = 0; k < count; ++k) {
    SweepRun run;
    run.seed = first + k;
    run.outcome = static_cast<RunOutcome>((first + k) % 4);
    run.detail = run.outcome == RunOutcome::kCollision ? "robot 'f1' touched a wall at (1, 2)" : "stuck";
    run.min_clearance_m = k == 1 ? std::numeric_limits<double>::infinity() : 0.1 + 1.0 / 3.0 * static_cast<double>(k);
    run.time_to_goal_s = run.outcome == RunOutcome::kSuccess ? 61.7 + 1e-13 * static_cast<double>(k) : -1.0;
    run.sim_time_s = 64.1 + static_cast<double>(k);
    r.runs.push_back(run);
  }
  count_outcomes(&r);
  r.wall_time_s = 1.5;
  return r;
}

class SweepMerge : public ::testing::Test {
 protected:
  // One folder per test and process: CTest runs the tests of this fixture in parallel.
  fs::path dir_ = fs::path(::testing::TempDir()) /
                  ("sweep_merge_test_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const SweepResult& result, const SweepHeader& h) {
    const fs::path d = dir_ / name;
    fs::create_directories(d);
    write_sweep_summary(result, h, d.string());
    return d.string();
  }
};

TEST_F(SweepMerge, TwoShardsEqualOneSweepInEveryCountAndPerSeed) {
  const SweepResult whole = runs(5, 8);
  const SweepOutput one = read_sweep_output(write("whole", whole, header(2)));
  SweepResult first = whole, second = whole;
  first.runs.resize(4);
  second.runs.erase(second.runs.begin(), second.runs.begin() + 4);
  count_outcomes(&first);
  count_outcomes(&second);
  // Given in reverse order: the merge sorts by seed.
  const SweepOutput merged = merge_sweep_outputs(
      {read_sweep_output(write("b", second, header(1))), read_sweep_output(write("a", first, header(1)))});

  EXPECT_EQ(merged.result.successes, whole.successes);
  EXPECT_EQ(merged.result.graceful_stops, whole.graceful_stops);
  EXPECT_EQ(merged.result.timeouts, whole.timeouts);
  EXPECT_EQ(merged.result.collisions, whole.collisions);
  EXPECT_EQ(merged.header.jobs, 2u);
  EXPECT_DOUBLE_EQ(merged.result.wall_time_s, 3.0);
  ASSERT_EQ(merged.header.shards.size(), 2u);
  EXPECT_EQ(fs::path(merged.header.shards[0]).filename(), "a");
  ASSERT_EQ(merged.result.runs.size(), whole.runs.size());
  for (std::size_t k = 0; k < whole.runs.size(); ++k) {
    const SweepRun &m = merged.result.runs[k], &w = one.result.runs[k];
    EXPECT_EQ(m.seed, whole.runs[k].seed);
    EXPECT_EQ(m.outcome, whole.runs[k].outcome);
    // Bit for bit, the numbers as the one sweep wrote them.
    EXPECT_EQ(m.min_clearance_m, whole.runs[k].min_clearance_m) << k;
    EXPECT_EQ(m.time_to_goal_s, w.time_to_goal_s);
    EXPECT_EQ(m.sim_time_s, w.sim_time_s);
    if (m.outcome != RunOutcome::kSuccess) {
      EXPECT_EQ(m.detail, whole.runs[k].detail);
    }
  }
  // The merged directory's rows are the one sweep's rows, byte for byte.
  const std::string out = write("merged", merged.result, merged.header);
  const auto read_all = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read_all(fs::path(out) / "runs.csv"), read_all(dir_ / "whole" / "runs.csv"));
  const SweepOutput reread = read_sweep_output(out);
  EXPECT_EQ(reread.header.faults_json, one.header.faults_json);
}

// A failed run a shard kept (sweep --keep-failures) stays linked from the merged summary,
// by an absolute path to the shard's folder, wherever the merged summary is written.
TEST_F(SweepMerge, AKeptFailedRunStaysFoundFromTheMergedSummary) {
  SweepResult first = runs(5, 4), second = runs(9, 4);
  ASSERT_NE(second.runs[1].outcome, RunOutcome::kSuccess);
  second.runs[1].replay_dir = "failures/" + std::to_string(second.runs[1].seed);
  const std::string b = write("b", second, header(1));
  fs::create_directories(fs::path(b) / second.runs[1].replay_dir);
  const SweepOutput merged =
      merge_sweep_outputs({read_sweep_output(write("a", first, header(1))), read_sweep_output(b)});
  const SweepRun& kept = merged.result.runs[5];
  ASSERT_EQ(kept.seed, second.runs[1].seed);
  EXPECT_TRUE(fs::path(kept.replay_dir).is_absolute()) << kept.replay_dir;
  EXPECT_TRUE(fs::is_directory(kept.replay_dir)) << kept.replay_dir;
  for (const SweepRun& r : merged.result.runs) {
    if (r.seed != kept.seed) {
      EXPECT_TRUE(r.replay_dir.empty()) << r.seed;
    }
  }
  // Written and read again, the merged summary names the same folder.
  const SweepOutput reread = read_sweep_output(write("merged", merged.result, merged.header));
  EXPECT_TRUE(fs::equivalent(reread.result.runs[5].replay_dir, kept.replay_dir));
}

void expect_refused(const std::vector<SweepOutput>& shards, const std::string& field, const std::string& words) {
  try {
    merge_sweep_outputs(shards);
    ADD_FAILURE() << "merged shards that differ in " << field;
  } catch (const formation::ConfigError& e) {
    EXPECT_EQ(e.key(), field);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST_F(SweepMerge, RefusesShardsOfAnotherScenarioFaultsOrBuild) {
  const SweepOutput a = read_sweep_output(write("a", runs(1, 4), header(1)));
  SweepHeader other = header(1);
  other.faults_json = R"({"scan_drop":0.2,"radio_loss":0.0})";
  expect_refused({a, read_sweep_output(write("faults", runs(5, 4), other))}, "faults", "0.2");
  other = header(1);
  other.build_fingerprint = "00000000000000cc";
  expect_refused({a, read_sweep_output(write("build", runs(5, 4), other))}, "build_fingerprint", "00000000000000cc");
  other = header(1);
  other.inputs_fingerprint = "00000000000000dd";
  expect_refused({a, read_sweep_output(write("inputs", runs(5, 4), other))}, "inputs_fingerprint", "differs from shard");
  other = header(1);
  other.scenario_name = "campus";
  expect_refused({a, read_sweep_output(write("name", runs(5, 4), other))}, "scenario", "campus");
}

TEST_F(SweepMerge, RefusesOverlappingAndMissingSeedsNamingThem) {
  const SweepOutput a = read_sweep_output(write("a", runs(1, 4), header(1)));
  expect_refused({a, read_sweep_output(write("overlap", runs(3, 4), header(1)))}, "seeds", "overlap shard");
  expect_refused({a, read_sweep_output(write("overlap2", runs(3, 4), header(1)))}, "seeds", "in seeds 3-4");
  expect_refused({read_sweep_output(write("gap", runs(8, 2), header(1))), a}, "seeds", "seeds 5-7 are missing");
}

TEST_F(SweepMerge, ReadingNamesTheFileAndFieldOfABadShard) {
  const std::string d = write("bad", runs(1, 4), header(1));
  {
    std::ofstream csv(fs::path(d) / "runs.csv", std::ios::app);
    csv << "5,success,0.5,10,12\n";  // a row the summary does not count
  }
  try {
    read_sweep_output(d);
    ADD_FAILURE() << "read a shard whose runs.csv disagrees with its summary";
  } catch (const formation::ConfigError& e) {
    EXPECT_EQ(e.key(), "runs");
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  {
    std::ofstream csv(fs::path(d) / "runs.csv");
    csv << "seed,outcome,min_clearance_m,time_to_goal_s,sim_time_s\n1,crashed,0.5,10,12\n";
  }
  EXPECT_THROW(read_sweep_output(d), formation::ConfigError);
  try {
    read_sweep_output((dir_ / "nothing").string());
    ADD_FAILURE() << "read a directory without a summary";
  } catch (const formation::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing/summary.json"), std::string::npos) << e.what();
  }
}

TEST_F(SweepMerge, InputsAreFingerprintedByContentNotPath) {
  const auto file = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  };
  const std::string a = file("a.yaml", "seed: 1\n"), copy = file("copy.yaml", "seed: 1\n");
  const std::string other = file("other.yaml", "seed: 2\n"), map = file("map.pgm", "P5 1 1 255 x");
  EXPECT_EQ(files_fingerprint({a, map}), files_fingerprint({copy, map}));
  EXPECT_NE(files_fingerprint({a, map}), files_fingerprint({other, map}));
  EXPECT_NE(files_fingerprint({a, map}), files_fingerprint({map, a}));
  // Bytes moved from one file to the next change it too: each file's size is part of it.
  EXPECT_NE(files_fingerprint({file("x", "ab"), file("y", "c")}), files_fingerprint({file("x2", "a"), file("y2", "bc")}));
  EXPECT_EQ(running_executable_fingerprint(), running_executable_fingerprint());
  EXPECT_EQ(running_executable_fingerprint().size(), 16u);
  try {
    files_fingerprint({a, (dir_ / "gone.yaml").string()});
    ADD_FAILURE() << "fingerprinted a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gone.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace harness
