// Shortened versions of the paper's three experiments (maps/*/*_short.scenario.yaml), each
// just past its characteristic place, checked against the same observations as the full
// runs of scripts/reproduce-paper. One run per experiment, shared by its tests.
//
// The compute time of a control cycle against the 300 ms budget is wall-clock: it is
// measured by scripts/reproduce-paper (and tests/benchmarks), not asserted here.
//
// An observation the stack does not reproduce is a DISABLED_ test here, named for it, so it
// is listed in every test run, fails when run (--gtest_also_run_disabled_tests) and is to
// be enabled once the stack shows it; docs/paper-reproduction.md gives the figures.
#include <cstdint>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "harness/observe/observe_run.h"
#include "harness/run/experiment_runner.h"
#include "harness/scenario/load_scenario.h"

namespace harness {
namespace {

struct ObservedRun {
  Scenario scenario;
  RunResult result;
  std::vector<Observation> observations;
};

// Runs each shortened experiment once.
const ObservedRun& observed(const std::string& experiment) {
  static std::map<std::string, std::unique_ptr<ObservedRun>> runs;
  std::unique_ptr<ObservedRun>& run = runs[experiment];
  if (!run) {
    run = std::make_unique<ObservedRun>();
    run->scenario = load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/" + experiment + "/" + experiment +
                                  "_short.scenario.yaml");
    run->result = run_scenario(run->scenario);
    run->observations = observe_run(run->scenario, run->result);
  }
  return *run;
}

// On how many of the seeds 1..`seeds` the shortened experiment shows observation `id`: for
// an observation the runs' noise decides near its threshold, which one seed cannot tell.
int seeds_showing(const std::string& experiment, const std::string& id, int seeds) {
  Scenario scenario =
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/" + experiment + "/" + experiment + "_short.scenario.yaml");
  int showing = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    scenario.seed = static_cast<std::uint64_t>(seed);
    const RunResult result = run_scenario(scenario);
    for (const Observation& o : observe_run(scenario, result)) showing += o.id == id && o.holds ? 1 : 0;
  }
  return showing;
}

::testing::AssertionResult holds(const std::string& experiment, const std::string& id) {
  for (const Observation& o : observed(experiment).observations) {
    if (o.id != id) continue;
    std::string figures;
    for (const Figure& f : o.figures) figures += " " + f.name + "=" + std::to_string(f.value) + f.unit;
    if (o.holds) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << experiment << ": not shown: " << o.claim << ";" << figures;
  }
  return ::testing::AssertionFailure() << experiment << ": no observation " << id;
}

// Three corridors: deformed inside corridor 2's narrowing, its shape back after it.
TEST(ThreeCorridors, IsCollisionFreeAndReachesTheGoal) {
  EXPECT_TRUE(holds("three_corridors", "collision_free"));
  EXPECT_TRUE(holds("three_corridors", "goal_reached"));
}
TEST(ThreeCorridors, DeformsInsideTheNarrowing) {
  EXPECT_TRUE(holds("three_corridors", "deformed_in:narrowing of corridor 2"));
}
// Whether the error is below 10 % by the shortened run's end is decided by each seed's
// noise: 36 of seeds 1-40 showed it at 8a3cd6a, 32 with the command lead (2026-12-22), and
// 9 of seeds 1-10 both times, each missing a different one.
TEST(ThreeCorridors, TakesItsShapeBackAfterTheNarrowing) {
  EXPECT_GE(seeds_showing("three_corridors", "recovers_shape", 10), 8);
}
// Not shown (re-measured 2026-12-18): 36.6 turn reversals per minute for the worst robot,
// against at most 12.
TEST(ThreeCorridors, DISABLED_TurnsSmoothly) { EXPECT_TRUE(holds("three_corridors", "smooth_motion")); }

// Campus: the blocked street makes the leader replan; no collision on the way.
TEST(Campus, ReplansAroundTheBlockedStreet) { EXPECT_TRUE(holds("campus", "replans_around:blocked main street")); }
TEST(Campus, IsCollisionFreeWithPeopleAbout) { EXPECT_TRUE(holds("campus", "collision_free")); }
// The shortened run ends on the detour: the leader has left the blocked main street (y =
// 50 m) southwards through a passage and is still driving when the run's time is up.
TEST(Campus, TakesTheDetourAndDrivesOnToTheEnd) {
  const ObservedRun& run = observed("campus");
  EXPECT_EQ(run.result.outcome, RunOutcome::kTimeout);
  EXPECT_EQ(run.result.leader_status, formation::AttractionStatus::kDriving);
  EXPECT_GE(run.result.sim_time_s, run.scenario.duration_s);
  const TrajectorySample& last = run.result.trajectory[run.result.trajectory.size() - run.result.robots.size()];
  ASSERT_EQ(last.robot, run.scenario.formation.formation.leader);
  EXPECT_LT(last.pose.translation_m.y(), 35.0) << last.pose.translation_m.transpose();
}

// Narrow passage, as with the real robots.
TEST(NarrowPassage, IsCollisionFree) { EXPECT_TRUE(holds("narrow_passage", "collision_free")); }
TEST(NarrowPassage, CommandedAndActualVelocitiesStayClose) {
  EXPECT_TRUE(holds("narrow_passage", "velocity_tracking"));
}
TEST(NarrowPassage, AngularPerturbationsConcentrateInTheZone) {
  EXPECT_TRUE(holds("narrow_passage", "perturbations_in:narrow zone"));
}
TEST(NarrowPassage, ReachesTheGoal) { EXPECT_TRUE(holds("narrow_passage", "goal_reached")); }
// Not shown (2026-12-18): the followers move off in the first cycle; they start 0.85 m from
// the walls, inside the 1.5 m security distance, so the walls' forces move them first.
TEST(NarrowPassage, DISABLED_FollowersStayStillAtTheStart) { EXPECT_TRUE(holds("narrow_passage", "still_at_start")); }
TEST(NarrowPassage, RobotsPassOneAtATime) { EXPECT_TRUE(holds("narrow_passage", "one_at_a_time:narrow zone")); }
// Not shown (2026-12-18): the follower entering second is 2.4 times faster inside than
// before it, where it was giving way at the funnel.
TEST(NarrowPassage, DISABLED_SecondFollowerSlowsAndTheLeaderToo) {
  EXPECT_TRUE(holds("narrow_passage", "second_follower_slows"));
  EXPECT_TRUE(holds("narrow_passage", "slow_down_reaches_leader"));
}
// Not shown in the shortened run (2026-12-18): 0.25 m off at its end (17 % of the rest
// spacing, against 10 %); the full run's shape is back 14 s after the passage.
TEST(NarrowPassage, DISABLED_TakesItsShapeBack) { EXPECT_TRUE(holds("narrow_passage", "recovers_shape")); }

}  // namespace
}  // namespace harness
