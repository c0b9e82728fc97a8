// The formation config loader: defaults, derived rest values, and every rejected case,
// each with an error that names the source, the key and the value.
#include "formation/config/load_formation_config.h"

#include <cmath>

#include <gtest/gtest.h>

#include "formation/common/angle.h"

namespace formation {
namespace {

const char* const kMinimal = R"(
formation:
  robots: [a, b, c]
  leader: a
  shape: {a: [0, 0], b: [-1, 1], c: [-1, -1]}
  links:
    - {robots: [a, b]}
    - {robots: [a, c], kind: linear}
    - {robots: [b, c], kind: torsional}
)";

// Expects parsing `yaml` to fail with a message that contains every one of `parts`.
void expect_rejected(const std::string& yaml, const std::vector<std::string>& parts) {
  try {
    parse_formation_config(yaml, "team.yaml");
    FAIL() << "accepted:\n" << yaml;
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("team.yaml", 0), 0u) << message;
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

std::string with(const std::string& extra) { return std::string(kMinimal) + extra; }

TEST(LoadFormationConfig, MinimalConfigTakesEveryDefault) {
  const FormationConfig config = parse_formation_config(kMinimal, "team.yaml");
  EXPECT_EQ(config.formation.robot_names, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(config.formation.leader, 0u);
  EXPECT_EQ(config.formation.angle_reference, AngleReference::kLeaderHeading);
  ASSERT_EQ(config.formation.linear_links.size(), 2u);
  ASSERT_EQ(config.formation.torsional_links.size(), 2u);
  EXPECT_NEAR(config.formation.linear_links[0].rest_distance_m, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(config.formation.torsional_links[0].rest_angle_rad, deg_to_rad(135.0), 1e-12);
  EXPECT_NEAR(config.formation.torsional_links[1].rest_angle_rad, deg_to_rad(-90.0), 1e-12);
  const FormationConfig defaults;
  EXPECT_EQ(config.gains.spring_stiffness_N_per_m, defaults.gains.spring_stiffness_N_per_m);
  EXPECT_EQ(config.scan.security_distance_m, defaults.scan.security_distance_m);
  EXPECT_EQ(config.robot.limits.max_forward_mps, defaults.robot.limits.max_forward_mps);
  EXPECT_EQ(config.controller.inputs.stale_teammate_policy, StaleTeammatePolicy::kBrake);
}

TEST(LoadFormationConfig, BundledTriangleLoads) {
  const FormationConfig config =
      load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
  EXPECT_EQ(config.formation.robot_count(), 3u);
  EXPECT_EQ(config.shape_offsets_leader_m.size(), 3u);
}

TEST(LoadFormationConfig, ValuesAreReadInTheirUnitsAndAnglesConvertedFromDegrees) {
  const FormationConfig config = parse_formation_config(with(R"(
gains: {spring_stiffness_N_per_m: 12.5}
environment: {corridor_angle_threshold_deg: 30}
robot: {limits: {max_angular_deg_per_s: 90}, actuator_time_constant_s: 0.3, command_latency_s: 0.12}
controller: {inputs: {stale_teammate_policy: drop_links}, control_period_s: 0.3,
             governor: {braking_limit: {teammate_position_sigmas: 2, return_memory_s: 1.5}}}
scan: {outlier_filter: {kind: statistical, mean_k: 5}}
)"), "team.yaml");
  EXPECT_EQ(config.gains.spring_stiffness_N_per_m, 12.5);
  EXPECT_NEAR(config.environment.corridor_angle_threshold_rad, M_PI / 6.0, 1e-12);
  EXPECT_NEAR(config.robot.limits.max_angular_radps, M_PI / 2.0, 1e-12);
  EXPECT_EQ(config.controller.inputs.stale_teammate_policy, StaleTeammatePolicy::kDropLinks);
  EXPECT_EQ(config.controller.control_period_s, 0.3);
  EXPECT_EQ(config.controller.governor.braking_limit.teammate_position_sigmas, 2.0);
  EXPECT_EQ(config.controller.governor.braking_limit.return_memory_s, 1.5);
  EXPECT_EQ(config.robot.actuator_time_constant_s, 0.3);
  EXPECT_EQ(config.robot.command_latency_s, 0.12);
  EXPECT_EQ(config.scan.outlier_filter.kind, OutlierFilterKind::kStatistical);
  EXPECT_EQ(config.scan.outlier_filter.mean_k, 5);
}

TEST(LoadFormationConfig, ExplicitRestValuesWithoutAShape) {
  const FormationConfig config = parse_formation_config(R"(
formation:
  robots: [a, b]
  leader: a
  links: [{robots: [a, b], rest_distance_m: 2.5, rest_angle_deg: 180}]
)", "team.yaml");
  EXPECT_EQ(config.formation.linear_links[0].rest_distance_m, 2.5);
  EXPECT_NEAR(config.formation.torsional_links[0].rest_angle_rad, M_PI, 1e-12);
  EXPECT_TRUE(config.shape_offsets_leader_m.empty());
}

TEST(LoadFormationConfig, CompleteLinksEveryPairBothWays) {
  const FormationConfig config = parse_formation_config(R"(
formation:
  robots: [a, b, c, d]
  leader: b
  shape: {a: [-1, 0], b: [0, 0], c: [-1, 1], d: [-2, 0]}
  links: complete
)", "team.yaml");
  EXPECT_EQ(config.formation.leader, 1u);
  EXPECT_EQ(config.formation.linear_links.size(), 6u);
  EXPECT_EQ(config.formation.torsional_links.size(), 6u);
}

TEST(LoadFormationConfigRejects, UnreadableFile) {
  try {
    load_formation_config("/nonexistent/team.yaml");
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/team.yaml"), std::string::npos);
  }
}

TEST(LoadFormationConfigRejects, InvalidYaml) { expect_rejected("formation: [a, b", {"not valid YAML"}); }

TEST(LoadFormationConfigRejects, MissingFormation) {
  expect_rejected("gains: {spring_stiffness_N_per_m: 3}\n", {"formation", "missing"});
}

TEST(LoadFormationConfigRejects, WrongType) {
  expect_rejected(with("gains: {spring_stiffness_N_per_m: stiff}\n"),
                  {"team.yaml:10", "gains.spring_stiffness_N_per_m", "expected a number", "'stiff'"});
  expect_rejected(with("gains: [1, 2]\n"), {"gains", "expected a map"});
  expect_rejected(with("scan: {segmentation: {min_points: 2.5}}\n"),
                  {"scan.segmentation.min_points", "whole number", "'2.5'"});
}

TEST(LoadFormationConfigRejects, NegativeGain) {
  expect_rejected(with("gains: {spring_stiffness_N_per_m: -3}\n"),
                  {"gains.spring_stiffness_N_per_m", "must be >= 0", "-3"});
  expect_rejected(with("gains: {torsional_stiffness_Nm_per_rad: -0.1}\n"),
                  {"gains.torsional_stiffness_Nm_per_rad", "-0.1"});
  expect_rejected(with("environment: {repulsion_gain_Nm2: -1}\n"), {"environment.repulsion_gain_Nm2", "-1"});
}

TEST(LoadFormationConfigRejects, OutOfRangeValues) {
  expect_rejected(with("scan: {security_distance_m: 0}\n"), {"scan.security_distance_m", "must be > 0"});
  expect_rejected(with("controller: {control_period_s: -0.1}\n"), {"controller.control_period_s"});
  expect_rejected(with("environment: {corridor_angle_threshold_deg: 120}\n"),
                  {"environment.corridor_angle_threshold_deg", "[0, 90]", "120"});
  expect_rejected(with("robot: {limits: {deadband_linear_mps: 0.8}}\n"),
                  {"robot.limits.deadband_linear_mps", "never move"});
  expect_rejected(with("gains: {spring_stiffness_N_per_m: .nan}\n"), {"finite number"});
  expect_rejected(with("controller: {governor: {braking_limit: {teammate_position_sigmas: -1}}}\n"),
                  {"controller.governor.braking_limit.teammate_position_sigmas", "must be >= 0", "-1"});
  expect_rejected(with("controller: {governor: {braking_limit: {return_memory_s: -2}}}\n"),
                  {"controller.governor.braking_limit.return_memory_s", "must be >= 0", "-2"});
  expect_rejected(with("robot: {command_latency_s: -0.1}\n"), {"robot.command_latency_s", "must be >= 0", "-0.1"});
  expect_rejected(with("robot: {actuator_time_constant_s: -0.15}\n"),
                  {"robot.actuator_time_constant_s", "must be >= 0", "-0.15"});
}

TEST(LoadFormationConfig, PlannerOptionsAreRead) {
  const FormationConfig config = parse_formation_config(
      with("planner: {lookahead_m: 1.5, local_window_cells: 100, nd: {security_distance_m: 0.3}}\n"), "team.yaml");
  EXPECT_EQ(config.planner.lookahead_m, 1.5);
  EXPECT_EQ(config.planner.local_window_cells, 100);
  EXPECT_EQ(config.planner.nd.security_distance_m, 0.3);
  EXPECT_EQ(config.planner.max_force_N, PlannerReactorOptions{}.max_force_N);
}

TEST(LoadFormationConfig, TheInflationProfilesAreRead) {
  const FormationConfig config = parse_formation_config(
      with("planner:\n  global_inflation: {lethal_margin_m: 0.1, cost_radius_m: 1.0, cost_scale: 3, cost_decay_per_m: 4}\n"
           "  local_inflation: {cost_scale: 1.5}\n"),
      "team.yaml");
  const PlannerInflationOptions& global = config.planner.global_inflation;
  EXPECT_EQ(global.lethal_margin_m, 0.1);
  EXPECT_EQ(global.cost_radius_m, 1.0);
  EXPECT_EQ(global.cost_scale, 3.0);
  EXPECT_EQ(global.cost_decay_per_m, 4.0);
  EXPECT_EQ(config.planner.local_inflation.cost_scale, 1.5);
  EXPECT_EQ(config.planner.local_inflation.lethal_margin_m, PlannerReactorOptions{}.local_inflation.lethal_margin_m);
  expect_rejected(with("planner: {global_inflation: {cost_scale: -1}}\n"), {"planner.global_inflation.cost_scale", "-1"});
  expect_rejected(with("planner: {local_inflation: {radius_m: 0.3}}\n"), {"planner.local_inflation.radius_m", "unknown key"});
}

TEST(LoadFormationConfigRejects, BadPlannerOptions) {
  expect_rejected(with("planner: {turn_gain: 1.5}\n"), {"planner.turn_gain", "[0, 1]", "1.5"});
  expect_rejected(with("planner: {local_window_cells: 8}\n"), {"planner.local_window_cells", ">= 16", "8"});
  expect_rejected(with("planner: {nd: {discontinuity_m: 0.4}}\n"), {"planner.nd.discontinuity_m", "robot's width"});
  expect_rejected(with("planner: {local_goal_margin_m: 5}\n"), {"planner.local_goal_margin_m", "half the local window"});
  expect_rejected(with("planner: {nd: {sectors: 90}}\n"), {"planner.nd.sectors", "unknown key"});
}

TEST(LoadFormationConfigRejects, UnknownKeys) {
  expect_rejected(with("gains: {spring_stifness_N_per_m: 3}\n"), {"gains.spring_stifness_N_per_m", "unknown key"});
  expect_rejected(with("controler: {}\n"), {"controler", "unknown key"});
}

TEST(LoadFormationConfigRejects, UnknownChoice) {
  expect_rejected(with("controller: {inputs: {stale_teammate_policy: panic}}\n"),
                  {"controller.inputs.stale_teammate_policy", "brake, drop_links", "'panic'"});
}

TEST(LoadFormationConfigRejects, UnknownRobotInALink) {
  expect_rejected(R"(
formation:
  robots: [a, b]
  leader: a
  shape: {a: [0, 0], b: [-1, 0]}
  links: [{robots: [a, zed]}]
)", {"team.yaml:6", "formation.links[0].robots[1]", "unknown robot 'zed'"});
}

TEST(LoadFormationConfigRejects, UnknownLeader) {
  expect_rejected(R"(
formation:
  robots: [a, b]
  leader: boss
  shape: {a: [0, 0], b: [-1, 0]}
  links: [{robots: [a, b]}]
)", {"formation.leader", "unknown robot 'boss'"});
}

TEST(LoadFormationConfigRejects, BadRobotLists) {
  expect_rejected("formation: {robots: [a], leader: a, links: complete}\n",
                  {"formation.robots", "at least two"});
  expect_rejected("formation: {robots: [a, a], leader: a, links: complete}\n",
                  {"formation.robots[1]", "duplicate robot name 'a'"});
  // A key that is not there at all (yaml-cpp's "zombie" node threw its own exception; found
  // by fuzzing).
  expect_rejected("formation: {leader: a, links: complete}\n", {"formation.robots", "at least two"});
}

TEST(LoadFormationConfigRejects, BadLinks) {
  const std::string head = "formation:\n  robots: [a, b, c]\n  leader: a\n  shape: {a: [0, 0], b: [-1, 1], c: [-1, -1]}\n";
  expect_rejected(head + "  links: [{robots: [a, a]}]\n", {"formation.links[0].robots", "two different"});
  expect_rejected(head + "  links: [{robots: [a, b]}, {robots: [b, a], kind: linear}, {robots: [a, c]}]\n",
                  {"formation.links[1]", "duplicate linear link"});
  expect_rejected(head + "  links: [{robots: [a, b], kind: spring}, {robots: [a, c]}]\n",
                  {"formation.links[0].kind", "'spring'"});
  expect_rejected(head + "  links: [{robots: [a, b]}]\n", {"formation.links", "robot 'c' is not linked to the leader"});
  expect_rejected(head + "  links: []\n", {"formation.links", "non-empty"});
  expect_rejected(head + "  links: [{robots: [a, b], rest_distance_m: -2}, {robots: [a, c]}]\n",
                  {"formation.links[0].rest_distance_m", "must be > 0", "-2"});
}

TEST(LoadFormationConfigRejects, RestValuesWithoutAShape) {
  expect_rejected("formation: {robots: [a, b], leader: a, links: [{robots: [a, b], kind: linear}]}\n",
                  {"formation.links[0]", "needs rest_distance_m"});
  expect_rejected("formation: {robots: [a, b], leader: a, links: [{robots: [a, b], kind: torsional}]}\n",
                  {"formation.links[0]", "needs rest_angle_deg"});
  expect_rejected("formation: {robots: [a, b], leader: a, links: complete}\n", {"'complete' needs a shape"});
}

TEST(LoadFormationConfigRejects, BadShapes) {
  const std::string head = "formation:\n  robots: [a, b]\n  leader: a\n  links: complete\n";
  expect_rejected(head + "  shape: {a: [0, 0]}\n", {"formation.shape.b", "missing"});
  expect_rejected(head + "  shape: {a: [0, 0], b: [1]}\n", {"formation.shape.b", "[x, y]"});
  expect_rejected(head + "  shape: {a: [1, 0], b: [0, 0]}\n", {"formation.shape.a", "[0, 0]"});
  expect_rejected(head + "  shape: {a: [0, 0], b: [0, 0]}\n", {"rest distance", "must be > 0"});
  expect_rejected(head + "  shape: {a: [0, 0], b: [1, 0], z: [2, 2]}\n", {"formation.shape.z", "unknown key"});
}

TEST(LoadFormationConfig, ReadsTheStallReliefOptions) {
  const FormationConfig defaults = parse_formation_config(kMinimal, "team.yaml");
  EXPECT_TRUE(defaults.controller.governor.stall_relief.enabled);
  EXPECT_DOUBLE_EQ(defaults.controller.governor.stall_relief.stall_time_s, 12.0);
  EXPECT_DOUBLE_EQ(defaults.controller.governor.stall_relief.stall_distance_m, 0.25);
  EXPECT_DOUBLE_EQ(defaults.controller.governor.stall_relief.release_distance_m, 1.0);
  const FormationConfig config = parse_formation_config(
      with("controller: {governor: {stall_relief: {enabled: false, stall_time_s: 30, stall_distance_m: 0.1, "
           "release_distance_m: 2}}}\n"),
      "team.yaml");
  EXPECT_FALSE(config.controller.governor.stall_relief.enabled);
  EXPECT_DOUBLE_EQ(config.controller.governor.stall_relief.stall_time_s, 30.0);
  EXPECT_DOUBLE_EQ(config.controller.governor.stall_relief.stall_distance_m, 0.1);
  EXPECT_DOUBLE_EQ(config.controller.governor.stall_relief.release_distance_m, 2.0);
  const std::string stall = "controller.governor.stall_relief.";
  const auto with_stall = [](const std::string& entry) {
    return with("controller: {governor: {stall_relief: {" + entry + "}}}\n");
  };
  expect_rejected(with_stall("stall_time_s: 0"), {stall + "stall_time_s", "must be > 0", "0"});
  expect_rejected(with_stall("stall_distance_m: -0.2"), {stall + "stall_distance_m", "-0.2"});
  expect_rejected(with_stall("release_distance_m: .inf"), {stall + "release_distance_m"});
  expect_rejected(with_stall("enabled: later"), {stall + "enabled", "later"});
}

TEST(LoadFormationConfig, ReadsTheTurnRoundOptions) {
  const FormationConfig defaults = parse_formation_config(kMinimal, "team.yaml");
  EXPECT_TRUE(defaults.controller.turn_round.enabled);
  EXPECT_DOUBLE_EQ(defaults.controller.turn_round.behind_deg, 135.0);
  EXPECT_DOUBLE_EQ(defaults.controller.turn_round.after_s, 3.0);
  EXPECT_DOUBLE_EQ(defaults.controller.turn_round.min_force_fraction, 0.1);
  const FormationConfig config = parse_formation_config(
      with("controller: {turn_round: {enabled: false, behind_deg: 150, after_s: 4.5, min_force_fraction: 0.25}}\n"),
      "team.yaml");
  EXPECT_FALSE(config.controller.turn_round.enabled);
  EXPECT_DOUBLE_EQ(config.controller.turn_round.behind_deg, 150.0);
  EXPECT_DOUBLE_EQ(config.controller.turn_round.after_s, 4.5);
  EXPECT_DOUBLE_EQ(config.controller.turn_round.min_force_fraction, 0.25);
  const std::string turn = "controller.turn_round.";
  const auto with_turn = [](const std::string& entry) { return with("controller: {turn_round: {" + entry + "}}\n"); };
  expect_rejected(with_turn("behind_deg: 90"), {turn + "behind_deg", "must be in (90, 180)", "90"});
  expect_rejected(with_turn("behind_deg: 180"), {turn + "behind_deg", "180"});
  expect_rejected(with_turn("after_s: 0"), {turn + "after_s", "must be > 0"});
  expect_rejected(with_turn("min_force_fraction: 1.5"), {turn + "min_force_fraction", "must be in [0, 1]", "1.5"});
  expect_rejected(with_turn("behind: 120"), {turn + "behind", "unknown key"});
}

TEST(LoadFormationConfig, ReadsTheLinkDetourOptions) {
  const FormationConfig defaults = parse_formation_config(kMinimal, "team.yaml");
  EXPECT_TRUE(defaults.controller.link_detour.enabled);
  EXPECT_DOUBLE_EQ(defaults.controller.link_detour.trail_spacing_m, 0.1);
  EXPECT_DOUBLE_EQ(defaults.controller.link_detour.trail_length_m, 10.0);
  const FormationConfig config = parse_formation_config(
      with("controller: {link_detour: {enabled: false, trail_spacing_m: 0.2, trail_length_m: 6}}\n"), "team.yaml");
  EXPECT_FALSE(config.controller.link_detour.enabled);
  EXPECT_DOUBLE_EQ(config.controller.link_detour.trail_spacing_m, 0.2);
  EXPECT_DOUBLE_EQ(config.controller.link_detour.trail_length_m, 6.0);
  const std::string detour = "controller.link_detour.";
  const auto with_detour = [](const std::string& entry) {
    return with("controller: {link_detour: {" + entry + "}}\n");
  };
  expect_rejected(with_detour("trail_spacing_m: 0"), {detour + "trail_spacing_m", "must be > 0", "0"});
  expect_rejected(with_detour("trail_spacing_m: 0.5, trail_length_m: 0.5"),
                  {detour + "trail_length_m", "must be > 0.5", "0.5"});
  expect_rejected(with_detour("trail: 3"), {detour + "trail", "unknown key"});
}

TEST(LoadFormationConfig, ReadsTheStallBackOffOptions) {
  const FormationConfig defaults = parse_formation_config(kMinimal, "team.yaml");
  EXPECT_TRUE(defaults.controller.governor.stall_relief.back_off);
  EXPECT_DOUBLE_EQ(defaults.controller.governor.stall_relief.back_off_distance_m, 0.5);
  EXPECT_DOUBLE_EQ(defaults.controller.governor.stall_relief.back_off_speed_mps, 0.1);
  const FormationConfig config = parse_formation_config(
      with("controller: {governor: {stall_relief: {back_off: false, back_off_distance_m: 0.3, "
           "back_off_speed_mps: 0.05}}}\n"),
      "team.yaml");
  EXPECT_FALSE(config.controller.governor.stall_relief.back_off);
  EXPECT_DOUBLE_EQ(config.controller.governor.stall_relief.back_off_distance_m, 0.3);
  EXPECT_DOUBLE_EQ(config.controller.governor.stall_relief.back_off_speed_mps, 0.05);
  const std::string stall = "controller.governor.stall_relief.";
  const auto with_stall = [](const std::string& entry) {
    return with("controller: {governor: {stall_relief: {" + entry + "}}}\n");
  };
  expect_rejected(with_stall("back_off_distance_m: 0"), {stall + "back_off_distance_m", "must be > 0", "0"});
  expect_rejected(with_stall("back_off_speed_mps: -0.1"), {stall + "back_off_speed_mps", "-0.1"});
  expect_rejected(with_stall("back_off: maybe"), {stall + "back_off", "maybe"});
}

}  // namespace
}  // namespace formation

namespace formation {
namespace {

// YAML allows lists and maps as keys ("? [a]: x"); yaml-cpp then throws its own
// conversion error when a key is read as a name, which escaped as a crash (found by fuzzing).
TEST(LoadFormationConfig, RejectsKeysThatAreNotNames) {
  expect_rejected(with("gains:\n  ? [a, b]\n  : 1\n"), {"gains", "plain key names", "a list"});
  expect_rejected(with("? {a: 1}\n: 2\n"), {"<top level>", "plain key names"});
}

}  // namespace
}  // namespace formation

namespace formation {
namespace {

TEST(LoadFormationConfig, ReadsTheCornerAndGoalOptions) {
  const FormationConfig config = parse_formation_config(with(R"(
environment: {endpoint_repulsion: false, endpoint_max_angle_deg: 45}
planner: {slow_down_min_fraction: 0.5, prior_wall_tolerance_m: 0.2, global_map_range_m: 3.0}
)"), "team.yaml");
  EXPECT_FALSE(config.environment.endpoint_repulsion);
  EXPECT_NEAR(config.environment.endpoint_max_angle_rad, M_PI / 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(config.planner.slow_down_min_fraction, 0.5);
  EXPECT_DOUBLE_EQ(config.planner.prior_wall_tolerance_m, 0.2);
  EXPECT_DOUBLE_EQ(config.planner.global_map_range_m, 3.0);
  const FormationConfig defaults = parse_formation_config(kMinimal, "team.yaml");
  EXPECT_TRUE(defaults.environment.endpoint_repulsion);
  EXPECT_DOUBLE_EQ(defaults.planner.slow_down_min_fraction, 0.3);
  expect_rejected(with("environment: {endpoint_max_angle_deg: 95}\n"), {"environment.endpoint_max_angle_deg", "95"});
  expect_rejected(with("planner: {slow_down_min_fraction: 1.5}\n"), {"planner.slow_down_min_fraction", "1.5"});
  expect_rejected(with("planner: {prior_wall_tolerance_m: -0.1}\n"), {"planner.prior_wall_tolerance_m", "-0.1"});
  expect_rejected(with("planner: {global_map_range_m: 0}\n"), {"planner.global_map_range_m", "0"});
}

TEST(LoadFormationConfig, BackingUpIsOffUnlessAsked) {
  EXPECT_FALSE(parse_formation_config(kMinimal, "team.yaml").controller.drive_backward);
  EXPECT_TRUE(parse_formation_config(with("controller: {drive_backward: true}\n"), "team.yaml").controller.drive_backward);
  expect_rejected(with("controller: {drive_backward: sometimes}\n"), {"controller.drive_backward", "sometimes"});
}

// A config written for the flat controller block of earlier versions is refused with the
// key's new place named.
TEST(LoadFormationConfigRejects, KeysOfTheEarlierFormatNameTheirNewPlace) {
  expect_rejected(with("motion_limits: {max_forward_mps: 0.5}\n"), {"motion_limits", "moved", "robot.limits"});
  expect_rejected(with("motion_model: {mass_kg: 20}\n"), {"motion_model", "robot.dynamics"});
  expect_rejected(with("controller: {give_way_side_m: 1.0}\n"),
                  {"controller.give_way_side_m", "controller.governor.give_way.side_m"});
  expect_rejected(with("controller: {footprint_length_m: 0.6}\n"), {"controller.footprint_length_m", "robot.footprint.length_m"});
  expect_rejected(with("controller: {scan_timeout_s: 0.2}\n"), {"controller.inputs.scan_timeout_s"});
  expect_rejected(with("planner: {global_inflation_radius_m: 0.45}\n"),
                  {"planner.global_inflation_radius_m", "planner.global_inflation.lethal_margin_m"});
  expect_rejected(with("controller: {governor: {give_way: {behind_m: 0.6}}}\n"),
                  {"controller.governor.give_way.behind_m", "the follower behind gives way"});
  expect_rejected(with("controller: {governor: {give_way: {ahead_m: 0.8}}}\n"),
                  {"controller.governor.give_way.ahead_m", "controller.governor.give_way.along_m"});
}

}  // namespace
}  // namespace formation
