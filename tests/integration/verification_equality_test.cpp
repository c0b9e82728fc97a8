// The paper's six runs (three experiments, three and five robots, in full) verified the
// bounded way and the exhaustive way give the same verdicts, minima and recordings: the
// bounds skip only queries that cannot change them.
#include <string>

#include <gtest/gtest.h>

#include "harness/run/experiment_runner.h"
#include "harness/scenario/load_scenario.h"
#include "same_verdict.h"

namespace harness {
namespace {

class PaperRun : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperRun, BoundedVerificationEqualsExhaustive) {
  Scenario scenario = load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/" + GetParam() + ".scenario.yaml");
  const RunResult bounded = run_scenario(scenario);
  scenario.verify_exhaustively = true;
  const RunResult exhaustive = run_scenario(scenario);
  ASSERT_TRUE(bounded.verified && exhaustive.verified_exhaustively);
  testing::expect_same_verdict_and_minima(bounded, exhaustive);
  EXPECT_EQ(bounded.outcome, exhaustive.outcome);
  // The recordings' clearances are measured exactly either way, so the files are equal.
  ASSERT_EQ(bounded.trajectory.size(), exhaustive.trajectory.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < bounded.trajectory.size(); ++i) {
    differing += bounded.trajectory[i].clearance_m != exhaustive.trajectory[i].clearance_m ||
                 bounded.trajectory[i].pose.translation_m != exhaustive.trajectory[i].pose.translation_m;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(bounded.sim_time_s, 60.0);  // the whole run, not a prefix
}

INSTANTIATE_TEST_SUITE_P(SixRuns, PaperRun,
                         ::testing::Values("three_corridors/three_corridors", "three_corridors/three_corridors_5",
                                           "campus/campus", "campus/campus_5", "narrow_passage/narrow_passage",
                                           "narrow_passage/narrow_passage_5"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           return name.substr(name.find('/') + 1);
                         });

}  // namespace
}  // namespace harness
