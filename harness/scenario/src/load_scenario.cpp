#include "harness/scenario/load_scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "formation/config/detail/yaml_reader.h"
#include "formation/config/load_formation_config.h"
#include "formation/maps/load_map.h"
#include "harness/scenario/time_budget.h"
#include "read_observations.h"

namespace harness {
namespace {

using namespace formation::yaml_reader;
using formation::ConfigError;

std::string resolve(const std::string& scenario_path, const std::string& relative) {
  const std::filesystem::path p(relative);
  return p.is_absolute() ? relative : (std::filesystem::path(scenario_path).parent_path() / p).string();
}

formation::OccupancyMap read_map(const Context& ctx, const std::string& path, const YAML::Node& node,
                                 const std::string& key) {
  MapReader m(ctx, node, key);
  if (!node.IsDefined() || !node.IsMap()) ctx.fail(node, key, "expected a map with 'yaml' or 'stage_bitmap'");
  formation::OccupancyMap map;
  if (m.has("yaml")) {
    map = formation::load_map_server_yaml(resolve(path, read_string(ctx, m.child("yaml"), m.key_path("yaml"))));
  } else if (m.has("stage_bitmap")) {
    const std::string image = resolve(path, read_string(ctx, m.child("stage_bitmap"), m.key_path("stage_bitmap")));
    if (!m.has("size_m")) ctx.fail(node, m.key_path("size_m"), "missing ([width, height] of the bitmap in metres)");
    const Eigen::Vector2d size = read_point(ctx, m.child("size_m"), m.key_path("size_m"));
    const Eigen::Vector2d centre =
        m.has("centre_m") ? read_point(ctx, m.child("centre_m"), m.key_path("centre_m")) : Eigen::Vector2d::Zero();
    map = formation::load_stage_bitmap(image, size, centre);
  } else {
    ctx.fail(node, key, "needs 'yaml' (a map_server file) or 'stage_bitmap' (an image with size_m)");
  }
  m.finish();
  return map;
}

void read_faults(const Context& ctx, const YAML::Node& node, const std::vector<std::string>& robots, FaultModel* f) {
  MapReader r(ctx, node, "faults");
  f->scan_drop_probability = r.real("scan_drop", f->scan_drop_probability, between(0.0, 1.0));
  f->spurious_reading_probability = r.real("spurious_readings", f->spurious_reading_probability, between(0.0, 1.0));
  f->localisation_drift_m_per_sqrt_s =
      r.real("drift_m_per_sqrt_s", f->localisation_drift_m_per_sqrt_s, non_negative());
  const auto robot_name = [&](MapReader& m, const std::string& key) {
    const YAML::Node name = m.child(key);
    const std::string value = read_string(ctx, name, m.key_path(key));
    if (std::find(robots.begin(), robots.end(), value) == robots.end()) {
      ctx.fail(name, m.key_path(key), "'" + value + "' is not a robot of the formation");
    }
    return value;
  };
  if (r.has("radio_blackout")) {
    MapReader b(ctx, r.child("radio_blackout"), "faults.radio_blackout");
    RadioBlackout blackout;
    blackout.robot = robot_name(b, "robot");
    blackout.from_s = b.real("from_s", 0.0, non_negative());
    blackout.duration_s = b.real("duration_s", 1.0, positive());
    b.finish();
    f->radio_blackout = blackout;
  }
  if (r.has("timing")) {
    MapReader t(ctx, r.child("timing"), "faults.timing");
    f->timing.delay_s = t.real("delay_ms", 1000.0 * f->timing.delay_s, non_negative()) / 1000.0;
    f->timing.jitter_s = t.real("jitter_ms", 1000.0 * f->timing.jitter_s, non_negative()) / 1000.0;
    f->timing.missed_cycle_probability =
        t.real("missed_cycle_probability", f->timing.missed_cycle_probability, between(0.0, 1.0));
    f->timing.bunched_scan_probability =
        t.real("bunched_scan_probability", f->timing.bunched_scan_probability, between(0.0, 1.0));
    t.finish();
  }
  if (r.has("robot_failure")) {
    MapReader b(ctx, r.child("robot_failure"), "faults.robot_failure");
    RobotFailure failure;
    failure.robot = robot_name(b, "robot");
    failure.kind = b.choice<RobotFailure::Kind>("kind", RobotFailure::Kind::kMotorFailure,
                                               {{"motor_failure", RobotFailure::Kind::kMotorFailure},
                                                {"disappears", RobotFailure::Kind::kDisappears}});
    failure.at_s = b.real("at_s", 0.0, non_negative());
    b.finish();
    f->robot_failure = failure;
  }
  r.finish();
}

}  // namespace

void check_scenario_geometry(const Scenario& s) {
  const formation::OccupancyMap& map = s.world_map;
  const auto where = [](const Eigen::Vector2d& p) {
    std::ostringstream out;
    out << "(" << p.x() << ", " << p.y() << ")";
    return out.str();
  };
  if (!map.geometry.contains_point(s.goal_world_m)) {
    throw ConfigError(s.source, "goal", "lies outside the map, at " + where(s.goal_world_m));
  }
  if (map.occupied_at_point(s.goal_world_m)) {
    throw ConfigError(s.source, "goal", "lies inside a wall, at " + where(s.goal_world_m));
  }
  const std::vector<Eigen::Vector2d>& shape = s.formation.shape_offsets_leader_m;
  std::vector<Eigen::Vector2d> centres;
  for (std::size_t k = 0; k < shape.size(); ++k) centres.push_back(s.T_world_leader_start.transform_point(shape[k]));
  const formation::Footprint& footprint = s.formation.robot.footprint;
  const double half_length = 0.5 * footprint.length_m, half_width = 0.5 * footprint.width_m;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const std::string robot = "robot '" + s.formation.formation.robot_names[k] + "'";
    // Every cell under the footprint must be free.
    const formation::Pose2 T_world_robot{centres[k], s.T_world_leader_start.heading_rad};
    const double step = 0.5 * map.geometry.resolution_m;
    for (double u = -half_length; u <= half_length + 1e-9; u += step) {
      for (double v = -half_width; v <= half_width + 1e-9; v += step) {
        const Eigen::Vector2d p = T_world_robot.transform_point({u, v});
        if (!map.geometry.contains_point(p)) {
          throw ConfigError(s.source, "start", robot + " would start outside the map, at " + where(centres[k]));
        }
        if (map.occupied_at_point(p)) {
          throw ConfigError(s.source, "start", robot + " would start inside a wall, at " + where(centres[k]));
        }
      }
    }
    for (std::size_t j = 0; j < k; ++j) {
      if ((centres[j] - centres[k]).norm() < 2.0 * footprint.circumradius_m()) {
        throw ConfigError(s.source, "start",
                          robot + " would overlap robot '" + s.formation.formation.robot_names[j] +
                              "' (centres " + std::to_string((centres[j] - centres[k]).norm()) + " m apart)");
      }
    }
  }
}

// A variant names its base scenario with `base:`; the base's top-level keys fill in the
// ones the variant leaves out. Paths resolve from the variant's folder, so the base must
// lie beside it; a base has no base of its own.
YAML::Node with_base(const Context& ctx, const std::string& path, YAML::Node root, std::vector<std::string>* files) {
  const YAML::Node base_node = root["base"];
  if (!base_node.IsDefined()) return root;
  const std::string base_name = read_string(ctx, base_node, "base");
  const std::filesystem::path base_path = resolve(path, base_name);
  if (base_path.parent_path().lexically_normal() != std::filesystem::path(resolve(path, "x")).parent_path().lexically_normal()) {
    ctx.fail(base_node, "base", "'" + base_name + "' must lie in the variant's folder (paths resolve from there)");
  }
  const YAML::Node base = load_yaml_map(base_path.string());
  files->push_back(base_path.lexically_normal().string());
  if (base["base"].IsDefined()) ctx.fail(base_node, "base", "'" + base_name + "' has a base of its own; one level only");
  YAML::Node merged(YAML::NodeType::Map);
  for (const auto& entry : base) merged[key_name(ctx, entry.first, "")] = entry.second;
  for (const auto& entry : root) {
    const std::string key = key_name(ctx, entry.first, "");
    if (key != "base") merged[key] = entry.second;
  }
  return merged;
}

Scenario load_scenario(const std::string& path) {
  const Context ctx(path);
  Scenario s;
  s.source = std::filesystem::absolute(path).lexically_normal().string();
  s.input_files.push_back(s.source);
  const YAML::Node root = with_base(ctx, path, load_yaml_map(path), &s.input_files);
  MapReader r(ctx, root, "");
  s.name = r.has("name") ? read_string(ctx, r.child("name"), "name") : std::filesystem::path(path).stem().string();

  if (!r.has("map")) ctx.fail(root, "map", "missing");
  s.world_map = read_map(ctx, path, r.child("map"), "map");
  s.leader_map = r.has("leader_map") ? read_map(ctx, path, r.child("leader_map"), "leader_map") : s.world_map;

  if (!r.has("formation")) ctx.fail(root, "formation", "missing (the formation config file)");
  const std::string formation_path = resolve(path, read_string(ctx, r.child("formation"), "formation"));
  s.formation = formation::load_formation_config(formation_path);
  s.input_files.push_back(formation_path);
  for (const formation::OccupancyMap* map : {&s.world_map, &s.leader_map}) {
    for (const std::string& file : {map->source, map->image_path}) {
      if (std::find(s.input_files.begin(), s.input_files.end(), file) == s.input_files.end()) s.input_files.push_back(file);
    }
  }
  if (s.formation.shape_offsets_leader_m.empty()) {
    ctx.fail(root["formation"], "formation", "the formation config needs a shape, to place the robots");
  }

  if (!r.has("start")) ctx.fail(root, "start", "missing ({x_m, y_m, heading_deg})");
  MapReader start(ctx, r.child("start"), "start");
  s.T_world_leader_start.translation_m = {start.real("x_m", 0.0, any_value()), start.real("y_m", 0.0, any_value())};
  s.T_world_leader_start.heading_rad = start.angle_deg("heading_deg", 0.0, between(-360.0, 360.0));
  start.finish();
  if (!r.has("goal")) ctx.fail(root, "goal", "missing ([x, y] in metres)");
  s.goal_world_m = read_point(ctx, r.child("goal"), "goal");

  s.leader_planner = r.choice<LeaderPlanner>(
      "leader_planner", s.leader_planner,
      {{"planner_reactor", LeaderPlanner::kPlannerReactor}, {"straight_line", LeaderPlanner::kStraightLine}});
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0));
  const bool duration_given = r.has("duration_s");
  s.duration_s = r.real("duration_s", s.duration_s, positive());
  s.physics_step_s = r.real("physics_step_ms", 1000.0 * s.physics_step_s, positive()) / 1000.0;
  s.control_period_s = r.real("control_period_ms", 1000.0 * s.control_period_s, positive()) / 1000.0;
  if (s.control_period_s < s.physics_step_s - 1e-12) {
    ctx.fail(root["control_period_ms"], "control_period_ms", "must not be shorter than physics_step_ms");
  }
  s.verify = r.boolean("verify", true);

  MapReader laser(ctx, r.child("laser"), "laser");
  s.laser.field_of_view_rad = laser.angle_deg("field_of_view_deg", s.laser.field_of_view_rad, between(1.0, 360.0));
  s.laser.angle_increment_rad = laser.angle_deg("resolution_deg", s.laser.angle_increment_rad, between(0.1, 10.0));
  s.laser.max_range_m = laser.real("max_range_m", s.laser.max_range_m, positive());
  s.laser.range_noise_sigma_m = laser.real("noise_sigma_m", s.laser.range_noise_sigma_m, non_negative());
  s.laser.T_robot_sensor.translation_m.x() = laser.real("forward_m", s.laser.T_robot_sensor.translation_m.x(), any_value());
  laser.finish();

  // The simulated robots are the formation config's robot model, the one the controller
  // drives and the verifier checks: a scenario does not describe them a second time.
  if (r.has("robot")) {
    ctx.fail(r.child("robot"), "robot", "moved: the robot model is the formation config's 'robot' section");
  }

  MapReader localisation(ctx, r.child("localisation"), "localisation");
  s.localisation.position_sigma_m =
      localisation.real("position_sigma_m", s.localisation.position_sigma_m, non_negative());
  s.localisation.heading_sigma_rad =
      localisation.angle_deg("heading_sigma_deg", s.localisation.heading_sigma_rad, non_negative());
  localisation.finish();

  MapReader odometry(ctx, r.child("odometry"), "odometry");
  s.odometry.enabled = odometry.boolean("enabled", s.odometry.enabled);
  s.odometry.linear_scale_sigma = odometry.real("linear_scale_sigma", s.odometry.linear_scale_sigma, non_negative());
  s.odometry.angular_scale_sigma = odometry.real("angular_scale_sigma", s.odometry.angular_scale_sigma, non_negative());
  odometry.finish();

  MapReader radio(ctx, r.child("radio"), "radio");
  s.radio.latency_s = radio.real("latency_ms", 1000.0 * s.radio.latency_s, non_negative()) / 1000.0;
  s.radio.loss_probability = radio.real("loss", s.radio.loss_probability, between(0.0, 1.0));
  radio.finish();

  const YAML::Node people = r.child("people");
  if (people.IsDefined()) {
    if (!people.IsSequence()) ctx.fail(people, "people", "expected a list, got " + describe(people));
    for (std::size_t k = 0; k < people.size(); ++k) {
      const std::string key = "people[" + std::to_string(k) + "]";
      MapReader p(ctx, people[k], key);
      WalkingPerson person;
      const YAML::Node path_node = p.child("path");
      if (!path_node.IsSequence() || path_node.size() == 0) {
        ctx.fail(path_node.IsDefined() ? path_node : people[k], p.key_path("path"), "expected a list of [x, y] points");
      }
      for (std::size_t j = 0; j < path_node.size(); ++j) {
        person.waypoints_world_m.push_back(read_point(ctx, path_node[j], p.key_path("path[" + std::to_string(j) + "]")));
      }
      person.speed_mps = p.real("speed_mps", person.speed_mps, positive());
      person.radius_m = p.real("radius_m", person.radius_m, positive());
      person.start_time_s = p.real("start_s", person.start_time_s, non_negative());
      person.back_and_forth = p.boolean("back_and_forth", false);
      p.finish();
      s.people.push_back(person);
    }
  }
  read_faults(ctx, r.child("faults"), s.formation.formation.robot_names, &s.faults);
  if (r.has("observations")) s.observations = read_observations(ctx, r.child("observations"), s.world_map);
  r.finish();
  check_scenario_geometry(s);
  // Left out, the budget follows the map, as in quick mode: the leader's first plan.
  if (!duration_given) {
    s.duration_s = std::ceil(time_budget(s.leader_map, s.formation.planner, s.formation.robot.footprint,
                                         s.T_world_leader_start.translation_m, s.goal_world_m)
                                 .duration_s);
  }
  return s;
}

}  // namespace harness
