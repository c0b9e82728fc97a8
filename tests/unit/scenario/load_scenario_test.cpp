// Scenario files: the bundled default loads, and every kind of bad input is rejected with
// the file, key and value named.
#include "harness/scenario/load_scenario.h"
#include "harness/scenario/time_budget.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

namespace harness {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(FORMATION_SOURCE_DIR) + "/maps/demo/";

class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("formation_scenarios_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A scenario using the bundled map and triangle, with `extra` lines and `start`/`goal`.
  std::string write(const std::string& body) {
    const std::string path = (dir_ / "s.yaml").string();
    std::ofstream(path) << "map: {yaml: " << kDemo << "narrowing_corridor.yaml}\n"
                        << "formation: " << FORMATION_SOURCE_DIR << "/plugin/config/triangle.yaml\n"
                        << body;
    return path;
  }

  void expect_rejected(const std::string& body, const std::vector<std::string>& parts) {
    const std::string path = write(body);
    try {
      load_scenario(path);
      FAIL() << "accepted:\n" << body;
    } catch (const formation::ConfigError& error) {
      const std::string message = error.what();
      for (const std::string& part : parts) {
        EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
      }
    }
  }

  fs::path dir_;
};

const char* const kGood = "start: {x_m: 0, y_m: 0, heading_deg: 0}\ngoal: [25, 0]\n";

TEST_F(ScenarioFiles, BundledDefaultLoads) {
  const Scenario s = load_scenario(kDemo + "narrowing_corridor.scenario.yaml");
  EXPECT_EQ(s.name, "narrowing-corridor");
  EXPECT_EQ(s.formation.formation.robot_count(), 3u);
  EXPECT_EQ(s.goal_world_m, Eigen::Vector2d(25.0, 0.0));
  EXPECT_DOUBLE_EQ(s.physics_step_s, 0.01);
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.1);
  EXPECT_DOUBLE_EQ(s.formation.controller.control_period_s, 0.1);
  EXPECT_DOUBLE_EQ(s.radio.latency_s, 0.02);
  EXPECT_NEAR(s.localisation.heading_sigma_rad, 0.5 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(s.laser.beam_count(), 181u);
}

// Left out, the duration follows the map as in quick mode: the leader's first E* path
// (25 m here) at a formation's pace, with the budget's factor; given, it is kept.
TEST_F(ScenarioFiles, ADurationLeftOutIsTheBudgetOfTheLeadersFirstPlan) {
  const Scenario s = load_scenario(write(kGood));
  const TimeBudget budget =
      time_budget(s.leader_map, s.formation.planner, s.formation.robot.footprint, {0.0, 0.0}, {25.0, 0.0});
  ASSERT_TRUE(budget.path_length_m.has_value());
  EXPECT_DOUBLE_EQ(s.duration_s, std::ceil(budget.duration_s));
  EXPECT_NEAR(s.duration_s, 2.0 * 25.0 / kTypicalFormationSpeed_mps, 5.0);
  EXPECT_DOUBLE_EQ(load_scenario(write(std::string(kGood) + "duration_s: 50\n")).duration_s, 50.0);
}

TEST_F(ScenarioFiles, ReadsPeopleAndModels) {
  const Scenario s = load_scenario(write(std::string(kGood) + R"(
seed: 42
radio: {latency_ms: 100, loss: 0.25}
people:
  - {path: [[5, 1], [5, -1]], speed_mps: 0.8, back_and_forth: true}
)"));
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.radio.loss_probability, 0.25);
  ASSERT_EQ(s.people.size(), 1u);
  EXPECT_TRUE(s.people[0].back_and_forth);
  EXPECT_EQ(s.people[0].waypoints_world_m.size(), 2u);
  EXPECT_TRUE(s.odometry.enabled);  // by default
  const Scenario without = load_scenario(write(std::string(kGood) + "odometry: {enabled: false}\n"));
  EXPECT_FALSE(without.odometry.enabled);
  const Scenario sloppy = load_scenario(write(std::string(kGood) + "odometry: {linear_scale_sigma: 0.05}\n"));
  EXPECT_EQ(sloppy.odometry.linear_scale_sigma, 0.05);
  EXPECT_EQ(sloppy.odometry.angular_scale_sigma, OdometryModel{}.angular_scale_sigma);
}

TEST_F(ScenarioFiles, RejectsBadMapsAndFiles) {
  EXPECT_THROW(load_scenario((dir_ / "none.yaml").string()), formation::ConfigError);
  const std::string path = (dir_ / "s.yaml").string();
  std::ofstream(path) << "map: {yaml: missing.yaml}\n";
  EXPECT_THROW(load_scenario(path), formation::ConfigError);
  std::ofstream(path) << "formation: x.yaml\n";
  try {
    load_scenario(path);
    FAIL();
  } catch (const formation::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("map: missing"), std::string::npos) << e.what();
  }
  expect_rejected(std::string(kGood) + "map_extra: 1\n", {"map_extra", "unknown key"});
}

TEST_F(ScenarioFiles, RejectsStartsAndGoalsThatCannotBe) {
  expect_rejected("start: {x_m: 0, y_m: 0}\ngoal: [80, 0]\n", {"goal", "outside the map"});
  expect_rejected("start: {x_m: 0, y_m: 0}\ngoal: [12, 1.5]\n", {"goal", "inside a wall"});
  expect_rejected("start: {x_m: 12, y_m: 0}\ngoal: [25, 0]\n", {"start", "inside a wall"});  // in the narrowing
  expect_rejected("start: {x_m: 0, y_m: 1.2}\ngoal: [25, 0]\n", {"start", "robot 'left'", "inside a wall"});
}

TEST_F(ScenarioFiles, RejectsRobotsThatWouldStartOverlapping) {
  const std::string formation = (dir_ / "tight.yaml").string();
  std::ofstream(formation) << "formation: {robots: [a, b], leader: a, shape: {a: [0, 0], b: [-0.4, 0]}, "
                              "links: [{robots: [a, b]}]}\n";
  const std::string path = (dir_ / "s.yaml").string();
  std::ofstream(path) << "map: {yaml: " << kDemo << "narrowing_corridor.yaml}\nformation: " << formation << "\n"
                      << kGood;
  try {
    load_scenario(path);
    FAIL();
  } catch (const formation::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("would overlap robot 'a'"), std::string::npos) << e.what();
  }
}

TEST_F(ScenarioFiles, RejectsBadValues) {
  expect_rejected(std::string(kGood) + "physics_step_ms: 0\n", {"physics_step_ms", "must be > 0"});
  expect_rejected(std::string(kGood) + "physics_step_ms: 20\ncontrol_period_ms: 10\n",
                  {"control_period_ms", "shorter than physics_step_ms"});
  expect_rejected(std::string(kGood) + "radio: {loss: 1.5}\n", {"radio.loss", "[0, 1]", "1.5"});
  expect_rejected(std::string(kGood) + "laser: {noise_sigma_m: -0.1}\n", {"laser.noise_sigma_m", "-0.1"});
  expect_rejected(std::string(kGood) + "leader_planner: magic\n", {"leader_planner", "'magic'"});
  expect_rejected(std::string(kGood) + "verify: maybe\n", {"verify", "true or false", "'maybe'"});
  expect_rejected(std::string(kGood) + "duration_s: long\n", {"duration_s", "'long'"});
  expect_rejected(std::string(kGood) + "people: [{path: [], speed_mps: 1}]\n", {"people[0].path"});
  expect_rejected("goal: [25, 0]\n", {"start", "missing"});
  // The robots are the formation config's robot model, described once.
  expect_rejected(std::string(kGood) + "robot: {length_m: 0.51, width_m: 0.50}\n", {"robot", "moved", "formation config"});
  expect_rejected(std::string(kGood) + "faults: {scan_drop: 2}\n", {"faults.scan_drop", "[0, 1]", "2"});
  expect_rejected(std::string(kGood) + "faults: {radio_blackout: {robot: ghost, from_s: 1, duration_s: 2}}\n",
                  {"faults.radio_blackout.robot", "'ghost'", "not a robot"});
  expect_rejected(std::string(kGood) + "faults: {robot_failure: {robot: left, kind: explodes}}\n",
                  {"faults.robot_failure.kind", "'explodes'"});
  expect_rejected(std::string(kGood) + "faults: {lightning: 1}\n", {"faults", "lightning"});
  expect_rejected(std::string(kGood) + "odometry: {angular_scale_sigma: -0.02}\n",
                  {"odometry.angular_scale_sigma", "-0.02"});
  expect_rejected(std::string(kGood) + "odometry: {enabled: 2}\n", {"odometry.enabled", "true or false", "'2'"});
}

TEST_F(ScenarioFiles, ReadsFaults) {
  const Scenario s = load_scenario(write(std::string(kGood) +
                                         "faults:\n  scan_drop: 0.1\n  spurious_readings: 0.01\n  drift_m_per_sqrt_s: 0.02\n"
                                         "  radio_blackout: {robot: left, from_s: 3, duration_s: 2}\n"
                                         "  robot_failure: {robot: right, kind: disappears, at_s: 9}\n"));
  EXPECT_EQ(s.faults.scan_drop_probability, 0.1);
  EXPECT_EQ(s.faults.spurious_reading_probability, 0.01);
  EXPECT_EQ(s.faults.localisation_drift_m_per_sqrt_s, 0.02);
  ASSERT_TRUE(s.faults.radio_blackout);
  EXPECT_EQ(s.faults.radio_blackout->robot, "left");
  EXPECT_EQ(s.faults.radio_blackout->duration_s, 2.0);
  ASSERT_TRUE(s.faults.robot_failure);
  EXPECT_EQ(s.faults.robot_failure->kind, RobotFailure::Kind::kDisappears);
  EXPECT_EQ(s.faults.robot_failure->at_s, 9.0);
}

TEST_F(ScenarioFiles, ReadsTimingFaultsInMillisecondsAndRejectsBadOnes) {
  const Scenario s = load_scenario(write(std::string(kGood) +
                                         "faults:\n  timing: {delay_ms: 50, jitter_ms: 100, missed_cycle_probability: 0.1,"
                                         " bunched_scan_probability: 0.2}\n"));
  EXPECT_DOUBLE_EQ(s.faults.timing.delay_s, 0.05);
  EXPECT_DOUBLE_EQ(s.faults.timing.jitter_s, 0.1);
  EXPECT_EQ(s.faults.timing.missed_cycle_probability, 0.1);
  EXPECT_EQ(s.faults.timing.bunched_scan_probability, 0.2);
  const Scenario none = load_scenario(write(kGood));
  EXPECT_EQ(none.faults.timing.delay_s, 0.0);
  EXPECT_EQ(none.faults.timing.missed_cycle_probability, 0.0);
  expect_rejected(std::string(kGood) + "faults: {timing: {delay_ms: -5}}\n", {"faults.timing.delay_ms", "-5"});
  expect_rejected(std::string(kGood) + "faults: {timing: {missed_cycle_probability: 1.5}}\n",
                  {"faults.timing.missed_cycle_probability", "1.5"});
  expect_rejected(std::string(kGood) + "faults: {timing: {late_ms: 5}}\n", {"faults.timing", "late_ms"});
}

}  // namespace
}  // namespace harness

namespace harness {
namespace {

TEST_F(ScenarioFiles, ReadsObservations) {
  const Scenario s = load_scenario(write(std::string(kGood) + R"(observations:
  control_budget_ms: 250
  narrow_zones:
    - {name: door, polygon: [[9, -1], [11, -1], [11, 1], [9, 1]]}
  max_turn_reversals_per_min: 8
  single_file_zone: {name: gap, polygon: [[9, -1], [11, -1], [10, 1]]}
  min_still_cycles_at_start: 20
  max_velocity_tracking_fraction: 0.1
)"));
  ASSERT_TRUE(s.observations);
  EXPECT_DOUBLE_EQ(s.observations->control_budget_s, 0.25);
  EXPECT_DOUBLE_EQ(s.observations->shape_tolerance_fraction, 0.10);
  ASSERT_EQ(s.observations->narrow_zones.size(), 1u);
  EXPECT_EQ(s.observations->narrow_zones[0].name, "door");
  EXPECT_TRUE(s.observations->narrow_zones[0].contains({10.0, 0.0}));
  EXPECT_EQ(*s.observations->max_turn_reversals_per_min, 8.0);
  EXPECT_EQ(s.observations->single_file_zone->polygon_world_m.size(), 3u);
  EXPECT_EQ(*s.observations->min_still_cycles_at_start, 20u);
  EXPECT_FALSE(s.observations->blocked_street);
  EXPECT_FALSE(load_scenario(write(kGood)).observations);
}

TEST_F(ScenarioFiles, RejectsBadObservations) {
  const std::string g = kGood;
  expect_rejected(g + "observations: {narrow_zones: [{name: a, polygon: [[0, 0], [1, 0]]}]}\n",
                  {"observations.narrow_zones[0].polygon", "at least three"});
  expect_rejected(g + "observations: {blocked_street: {polygon: [[0, 0], [1, 0], [1, 1]]}}\n",
                  {"observations.blocked_street.name", "missing"});
  expect_rejected(g + "observations: {single_file_zone: {name: z, polygon: [[0, 0], [1, 0], [2, 0]]}}\n",
                  {"observations.single_file_zone.polygon", "encloses no area"});
  expect_rejected(g + "observations: {single_file_zone: {name: z, polygon: [[0, 0], [500, 0], [1, 1]]}}\n",
                  {"observations.single_file_zone.polygon[1]", "outside the map"});
  expect_rejected(g + "observations: {max_turn_reversals_per_min: -1}\n", {"observations.max_turn_reversals_per_min", "-1"});
  expect_rejected(g + "observations: {min_still_cycles_at_start: 0}\n", {"observations.min_still_cycles_at_start"});
  expect_rejected(g + "observations: {control_budget_ms: 0}\n", {"observations.control_budget_ms"});
  expect_rejected(g + "observations: {narrow_zone: []}\n", {"observations.narrow_zone", "unknown key"});
}

}  // namespace
}  // namespace harness

namespace harness {
namespace {

TEST_F(ScenarioFiles, AVariantTakesItsBaseKeysAndReplacesSome) {
  write(std::string(kGood) + "name: base-run\nseed: 7\nduration_s: 50\n");
  const std::string variant = (dir_ / "v.yaml").string();
  std::ofstream(variant) << "base: s.yaml\nname: variant\nduration_s: 20\n";
  const Scenario v = load_scenario(variant);
  EXPECT_EQ(v.name, "variant");
  EXPECT_DOUBLE_EQ(v.duration_s, 20.0);
  EXPECT_EQ(v.seed, 7u);                                  // from the base
  EXPECT_EQ(v.goal_world_m, Eigen::Vector2d(25.0, 0.0));  // from the base
  // Every file the variant was read from is named, once each, for a sweep's fingerprint.
  const std::vector<std::string> inputs{fs::absolute(variant).lexically_normal().string(),
                                        (dir_ / "s.yaml").lexically_normal().string(),
                                        std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml",
                                        kDemo + "narrowing_corridor.yaml", kDemo + "narrowing_corridor.pgm"};
  ASSERT_EQ(v.input_files.size(), inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    EXPECT_EQ(fs::weakly_canonical(v.input_files[k]), fs::weakly_canonical(inputs[k])) << k;
  }
  const Scenario bundled = load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/campus/campus_5.scenario.yaml");
  EXPECT_EQ(bundled.formation.formation.robot_count(), 5u);
  EXPECT_TRUE(bundled.observations && bundled.observations->blocked_street);
}

TEST_F(ScenarioFiles, RejectsBasesElsewhereOrNested) {
  write(kGood);
  const std::string nested = (dir_ / "n.yaml").string();
  std::ofstream(nested) << "base: s.yaml\n";
  expect_rejected("base: n.yaml\n", {"base", "one level only"});
  expect_rejected("base: ../elsewhere.yaml\n", {"base", "variant's folder"});
  expect_rejected("base: none.yaml\n", {"none.yaml"});
}

}  // namespace
}  // namespace harness
