// The paper's six runs (three experiments, three and five robots, in full) verified the
// bounded way and the exhaustive way give the same verdicts, minima and recordings: the
// bounds skip only queries that cannot change them.
#include <string>

#include <gtest/gtest.h>

#include "harness/run/experiment_runner.h"
#include "harness/scenario/load_scenario.h"

namespace harness {
namespace {

class PaperRun : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperRun, BoundedVerificationEqualsExhaustive) {
  Scenario scenario = load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/" + GetParam() + ".scenario.yaml");
  const RunResult bounded = run_scenario(scenario);
  scenario.verify_exhaustively = true;
  const RunResult exhaustive = run_scenario(scenario);
  ASSERT_TRUE(bounded.verified && exhaustive.verified_exhaustively);
  EXPECT_EQ(bounded.collision_free, exhaustive.collision_free);
  EXPECT_EQ(bounded.collision_description, exhaustive.collision_description);
  EXPECT_EQ(bounded.outcome, exhaustive.outcome);
  EXPECT_EQ(bounded.min_clearance_m, exhaustive.min_clearance_m);
  EXPECT_EQ(bounded.min_clearance_time_s, exhaustive.min_clearance_time_s);
  EXPECT_EQ(bounded.min_clearance_robot, exhaustive.min_clearance_robot);
  EXPECT_EQ(bounded.min_clearance_where_m, exhaustive.min_clearance_where_m);
  EXPECT_EQ(bounded.min_inter_robot_distance_m, exhaustive.min_inter_robot_distance_m);
  ASSERT_EQ(bounded.robots.size(), exhaustive.robots.size());
  for (std::size_t k = 0; k < bounded.robots.size(); ++k) {
    EXPECT_EQ(bounded.robots[k].min_clearance_m, exhaustive.robots[k].min_clearance_m) << k;
  }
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
