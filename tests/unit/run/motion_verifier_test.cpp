// The run's verification step by step: a contact the continuous check finds within a
// step, with both ends of the step clear, counts as a collision and as zero clearance; the
// bounded checking gives the verdicts and minima of querying everything at every step.
#include "formation/robot/robot_model.h"
#include "harness/run/motion_verifier.h"
#include "harness/verify/collision_world.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "free_map.h"
#include "same_verdict.h"

namespace harness {
namespace {

// A Pioneer 3-AT footprint (RobotModel) at T_world_box.
OrientedBox pioneer_at(const formation::Pose2& T_world_box) { return place(formation::RobotModel{}.footprint, T_world_box); }

// A 4 m x 4 m map of 0.05 m cells with one wall a cell thin: x in [2, 2.05), y in [1, 3).
formation::OccupancyMap map_with_a_thin_wall() {
  formation::OccupancyMap map = formation::testing::free_map(80, 80, 0.05);
  for (int y = 20; y < 60; ++y) map.cells[map.geometry.linear({40, y})] = formation::CellOccupancy::kOccupied;
  return map;
}

RunResult fresh_result(std::size_t robots = 1) {
  RunResult result;
  result.robots.resize(robots);
  for (RobotFigures& f : result.robots) f.min_clearance_m = std::numeric_limits<double>::infinity();
  result.min_clearance_m = std::numeric_limits<double>::infinity();
  result.min_inter_robot_distance_m = std::numeric_limits<double>::infinity();
  return result;
}

TEST(MotionVerifier, ATouchWithinAStepIsACollisionAndZeroClearance) {
  const OrientedBox start = pioneer_at(formation::Pose2{{1.5, 2.0}, 0.0});
  MotionVerifier verifier(map_with_a_thin_wall(), {start}, {"leader"});
  RunResult result = fresh_result();
  // A step that ends 0.2 m short of the wall: clear, and the clearance closed form.
  const OrientedBox short_of_it = pioneer_at(formation::Pose2{{1.545, 2.0}, 0.0});
  verifier.check_step({start}, {short_of_it}, 0.01, {}, true, &result);
  EXPECT_TRUE(result.collision_free);
  EXPECT_NEAR(result.min_clearance_m, 2.0 - 1.545 - 0.255, 1e-9);
  // Through the wall in one step, clear of it at the end (0.2 m beyond).
  const OrientedBox beyond = pioneer_at(formation::Pose2{{2.505, 2.0}, 0.0});
  verifier.check_step({short_of_it}, {beyond}, 0.02, {}, true, &result);
  EXPECT_FALSE(result.collision_free);
  EXPECT_NE(result.collision_description.find("leader"), std::string::npos) << result.collision_description;
  EXPECT_EQ(result.min_clearance_m, 0.0);
  EXPECT_EQ(result.robots[0].min_clearance_m, 0.0);
  EXPECT_EQ(result.min_clearance_time_s, 0.02);
}

TEST(MotionVerifier, TwoRobotsThatPassThroughEachOtherWithinAStepCollide) {
  // Head on, 1.2 m apart centre to centre, each jumping 1.0 m: at the end they are 0.8 m
  // apart the other way round, clear, and they crossed.
  const formation::OccupancyMap map = formation::testing::free_map(80, 80, 0.05);
  const OrientedBox a0 = pioneer_at({{1.4, 2.0}, 0.0}), b0 = pioneer_at({{2.6, 2.0}, M_PI});
  MotionVerifier verifier(map, {a0, b0}, {"a", "b"});
  RunResult result = fresh_result(2);
  const OrientedBox a1 = pioneer_at({{2.4, 2.0}, 0.0}), b1 = pioneer_at({{1.6, 2.0}, M_PI});
  verifier.check_step({a0, b0}, {a1, b1}, 0.1, {}, true, &result);
  EXPECT_FALSE(result.collision_free);
  EXPECT_EQ(result.collision_description, "robots 'a' and 'b' touched at t = 0.100000 s");
  EXPECT_EQ(result.min_inter_robot_distance_m, 0.0);
  // Side by side and apart, the distance is the closed form: 1.0 m between centres less
  // the two half widths.
  MotionVerifier apart(map, {a0, pioneer_at({{1.4, 3.0}, 0.0})}, {"a", "b"});
  RunResult clear = fresh_result(2);
  apart.check_step({a0, pioneer_at({{1.4, 3.0}, 0.0})}, {pioneer_at({{1.45, 2.0}, 0.0}), pioneer_at({{1.45, 3.0}, 0.0})},
                   0.1, {}, true, &clear);
  EXPECT_TRUE(clear.collision_free);
  EXPECT_NEAR(clear.min_inter_robot_distance_m, 1.0 - 0.5, 1e-9);
}

TEST(MotionVerifier, APersonsDistanceIsTheClosedFormAndATouchNamesThePerson) {
  const formation::OccupancyMap map = formation::testing::free_map(80, 80, 0.05);
  const OrientedBox robot = pioneer_at({{1.0, 2.0}, 0.0});
  WalkingPerson person;
  person.waypoints_world_m = {{2.0, 2.0}, {1.0, 2.0}};
  person.speed_mps = 1.0;
  person.radius_m = 0.25;
  MotionVerifier verifier(map, {robot}, {"leader"});
  RunResult result = fresh_result();
  // At t = 0.2 s the person's centre is at x = 1.8: 0.8 - 0.255 - 0.25 from the front edge.
  verifier.check_step({robot}, {robot}, 0.2, {person}, true, &result);
  EXPECT_TRUE(result.collision_free);
  EXPECT_NEAR(result.min_clearance_m, 0.8 - 0.255 - 0.25, 1e-12);
  EXPECT_NEAR(verifier.last_clearance_m(0), 0.8 - 0.255 - 0.25, 1e-12);
  // At t = 0.5 s it is at x = 1.5, 0.005 m into the front edge.
  verifier.check_step({robot}, {robot}, 0.5, {person}, true, &result);
  EXPECT_FALSE(result.collision_free);
  EXPECT_EQ(result.collision_description, "robot 'leader' touched a person at t = 0.500000 s");
  EXPECT_EQ(result.min_clearance_m, 0.0);
}

// A random recording: robots driving and turning fast among random boxes, with people
// crossing, checked step by step until the first contact, as a run checks it.
struct Recording {
  formation::OccupancyMap map;
  std::vector<std::vector<OrientedBox>> steps;  // steps[t][k]
  std::vector<WalkingPerson> people;
  std::vector<bool> exact;  // the steps a recording measures exactly
  double dt_s = 0.01;
};

Recording random_recording(std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Recording rec;
  rec.map = formation::testing::free_map(80, 80, 0.05);
  const int boxes = static_cast<int>(u(*rng) * 8);
  for (int b = 0; b < boxes; ++b) {
    const int x0 = static_cast<int>(u(*rng) * 76), y0 = static_cast<int>(u(*rng) * 76);
    const int w = 1 + static_cast<int>(u(*rng) * 12), h = 1 + static_cast<int>(u(*rng) * 12);
    for (int y = y0; y < std::min(80, y0 + h); ++y) {
      for (int x = x0; x < std::min(80, x0 + w); ++x) rec.map.cells[rec.map.geometry.linear({x, y})] = formation::CellOccupancy::kOccupied;
    }
  }
  const int robots = 1 + static_cast<int>(u(*rng) * 4);
  const int people = static_cast<int>(u(*rng) * 3);
  for (int p = 0; p < people; ++p) {
    WalkingPerson person;
    person.waypoints_world_m = {{0.5 + 3.0 * u(*rng), 0.5 + 3.0 * u(*rng)}, {0.5 + 3.0 * u(*rng), 0.5 + 3.0 * u(*rng)}};
    person.speed_mps = 0.3 + 1.2 * u(*rng);
    person.back_and_forth = true;
    rec.people.push_back(person);
  }
  rec.dt_s = u(*rng) < 0.5 ? 0.01 : 0.1;
  // Starts clear of the walls and of each other, so that most recordings run a while.
  const CollisionWorld walls(rec.map, 1.0);
  std::vector<formation::Pose2> poses;
  std::vector<double> v(robots), w(robots);
  for (int k = 0, tries = 0; k < robots && tries < 1000; ++tries) {
    const formation::Pose2 pose{{0.5 + 3.0 * u(*rng), 0.5 + 3.0 * u(*rng)}, 2.0 * M_PI * u(*rng)};
    bool clear = walls.clearance_m(pioneer_at(pose)) > 0.05;
    for (const formation::Pose2& other : poses) {
      clear = clear && CollisionWorld::distance_between(pioneer_at(pose), pioneer_at(other)) > 0.05;
    }
    if (!clear) continue;
    poses.push_back(pose);
    v[k] = -0.3 + 1.3 * u(*rng);
    w[k] = -3.0 + 6.0 * u(*rng);
    ++k;
  }
  const int robots_placed = static_cast<int>(poses.size());
  const int steps = 40 + static_cast<int>(u(*rng) * 40);
  for (int t = 0; t <= steps; ++t) {
    std::vector<OrientedBox> frame;
    for (int k = 0; k < robots_placed; ++k) {
      frame.push_back(pioneer_at(poses[k]));
      if (u(*rng) < 0.1) {  // a new command now and then
        v[k] = -0.3 + 1.3 * u(*rng);
        w[k] = -3.0 + 6.0 * u(*rng);
      }
      poses[k].translation_m += rec.dt_s * v[k] * Eigen::Vector2d(std::cos(poses[k].heading_rad), std::sin(poses[k].heading_rad));
      poses[k].heading_rad += rec.dt_s * w[k];
    }
    rec.steps.push_back(frame);
    rec.exact.push_back(u(*rng) < 0.1);
  }
  return rec;
}

// Runs a recording through a verifier until its first contact.
RunResult check(const Recording& rec, MotionVerifier::Checking checking, std::size_t* skipped = nullptr,
                std::size_t* steps_checked = nullptr) {
  const std::size_t n = rec.steps.front().size();
  std::vector<std::string> names;
  for (std::size_t k = 0; k < n; ++k) names.push_back("r" + std::to_string(k));
  MotionVerifier verifier(rec.map, rec.steps.front(), names, checking);
  RunResult result = fresh_result(n);
  for (std::size_t t = 1; t < rec.steps.size() && result.collision_free; ++t) {
    verifier.check_step(rec.steps[t - 1], rec.steps[t], rec.dt_s * t, rec.people, rec.exact[t], &result);
  }
  if (skipped) *skipped = verifier.skipped_queries();
  if (steps_checked) *steps_checked = result.robots.empty() ? 0 : verifier.exact_queries() + verifier.skipped_queries();
  return result;
}

TEST(MotionVerifier, BoundedCheckingGivesTheVerdictsAndMinimaOfExhaustiveChecking) {
  std::mt19937 rng(2026);
  std::size_t touched = 0, clear = 0, near_misses = 0, skipped_in_all = 0, queries_in_all = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Recording rec = random_recording(&rng);
    if (rec.steps.front().empty()) continue;
    std::size_t skipped = 0, queries = 0;
    const RunResult bounded = check(rec, MotionVerifier::Checking::kBounded, &skipped, &queries);
    const RunResult exhaustive = check(rec, MotionVerifier::Checking::kExhaustive);
    SCOPED_TRACE("trial " + std::to_string(trial));
    testing::expect_same_verdict_and_minima(bounded, exhaustive);
    if (bounded.collision_free != exhaustive.collision_free) return;
    (bounded.collision_free ? clear : touched) += 1;
    near_misses += bounded.collision_free && bounded.min_clearance_m < 0.05;
    skipped_in_all += skipped;
    queries_in_all += queries;
  }
  // Touches, clear runs and near misses, and the shortcut taken for most queries.
  EXPECT_GT(touched, 200u);
  EXPECT_GT(clear, 200u);
  EXPECT_GT(near_misses, 30u);
  EXPECT_GT(skipped_in_all, queries_in_all / 2);
}

}  // namespace
}  // namespace harness
