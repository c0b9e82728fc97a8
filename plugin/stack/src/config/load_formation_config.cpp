#include "formation/config/load_formation_config.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "formation/common/angle.h"
#include "formation/config/detail/yaml_reader.h"

namespace formation {
namespace {

using namespace yaml_reader;


// ---------------------------------------------------------------------------------------
// The formation: robots, leader, shape, links.

enum class LinkKinds { kLinear, kTorsional, kBoth };

void add_link(const Context& ctx, const YAML::Node& where, const std::string& key,
              FormationConfig* config, RobotIndex a, RobotIndex b, LinkKinds kinds,
              std::optional<double> rest_distance_m, std::optional<double> rest_angle_rad) {
  FormationSpec& spec = config->formation;
  const std::vector<Eigen::Vector2d>& shape = config->shape_offsets_leader_m;
  const auto pair = "'" + spec.robot_names[a] + "'-'" + spec.robot_names[b] + "'";
  const auto same_pair = [&](RobotIndex x, RobotIndex y) {
    return (x == a && y == b) || (x == b && y == a);
  };
  if (kinds != LinkKinds::kTorsional) {
    for (const LinearLink& link : spec.linear_links) {
      if (same_pair(link.a, link.b)) ctx.fail(where, key, "duplicate linear link " + pair);
    }
    if (!rest_distance_m) {
      if (shape.empty()) {
        ctx.fail(where, key, "linear link " + pair + " needs rest_distance_m (no shape given)");
      }
      rest_distance_m = rest_distance_from_shape(shape, a, b);
    }
    if (*rest_distance_m < 1e-3) {
      std::ostringstream value;
      value << *rest_distance_m;
      ctx.fail(where, key, "rest distance of " + pair + " must be > 0, got " + value.str());
    }
    spec.linear_links.push_back({a, b, *rest_distance_m});
  }
  if (kinds != LinkKinds::kLinear) {
    for (const TorsionalLink& link : spec.torsional_links) {
      if (same_pair(link.a, link.b)) ctx.fail(where, key, "duplicate torsional link " + pair);
    }
    if (!rest_angle_rad) {
      if (shape.empty()) {
        ctx.fail(where, key, "torsional link " + pair + " needs rest_angle_deg (no shape given)");
      }
      rest_angle_rad = rest_angle_from_shape(shape, a, b);
    }
    spec.torsional_links.push_back({a, b, *rest_angle_rad});
  }
}

RobotIndex read_robot_name(const Context& ctx, const FormationSpec& spec, const YAML::Node& node,
                           const std::string& key) {
  const std::string name = read_string(ctx, node, key);
  const std::optional<RobotIndex> index = spec.find_robot(name);
  if (!index) ctx.fail(node, key, "unknown robot '" + name + "'");
  return *index;
}

void read_links(const Context& ctx, MapReader& formation, FormationConfig* config) {
  const std::string key = formation.key_path("links");
  const YAML::Node links = formation.child("links");
  FormationSpec& spec = config->formation;
  if (!links.IsDefined()) ctx.fail(links, key, "missing (a list of links, or 'complete')");
  if (links.IsScalar()) {
    if (links.Scalar() != "complete") {
      ctx.fail(links, key, "expected a list of links or 'complete', got " + describe(links));
    }
    if (config->shape_offsets_leader_m.empty()) ctx.fail(links, key, "'complete' needs a shape");
    for (RobotIndex a = 0; a < spec.robot_count(); ++a) {
      for (RobotIndex b = a + 1; b < spec.robot_count(); ++b) {
        add_link(ctx, links, key, config, a, b, LinkKinds::kBoth, std::nullopt, std::nullopt);
      }
    }
    return;
  }
  if (!links.IsSequence() || links.size() == 0) {
    ctx.fail(links, key, "expected a non-empty list of links, got " + describe(links));
  }
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::string link_key = key + "[" + std::to_string(k) + "]";
    MapReader link(ctx, links[k], link_key);
    const YAML::Node robots = link.child("robots");
    if (!robots.IsSequence() || robots.size() != 2) {
      ctx.fail(robots.IsDefined() ? robots : links[k], link.key_path("robots"),
               "expected two robot names, got " + describe(robots));
    }
    const RobotIndex a = read_robot_name(ctx, spec, robots[0], link.key_path("robots[0]"));
    const RobotIndex b = read_robot_name(ctx, spec, robots[1], link.key_path("robots[1]"));
    if (a == b) ctx.fail(robots, link.key_path("robots"), "a link needs two different robots");
    const LinkKinds kinds = link.choice<LinkKinds>(
        "kind", LinkKinds::kBoth,
        {{"linear", LinkKinds::kLinear}, {"torsional", LinkKinds::kTorsional}, {"both", LinkKinds::kBoth}});
    std::optional<double> rest_distance_m, rest_angle_rad;
    if (link.has("rest_distance_m")) rest_distance_m = link.real("rest_distance_m", 0.0, positive());
    if (link.has("rest_angle_deg")) {
      rest_angle_rad = link.angle_deg("rest_angle_deg", 0.0, between(-360.0, 360.0));
    }
    link.finish();
    add_link(ctx, links[k], link_key, config, a, b, kinds, rest_distance_m, rest_angle_rad);
  }
}

// Every robot must reach the leader through links, or it has nothing to follow.
void check_connected(const Context& ctx, const YAML::Node& where, const std::string& key,
                     const FormationSpec& spec) {
  std::vector<bool> reached(spec.robot_count(), false);
  std::vector<RobotIndex> frontier{spec.leader};
  reached[spec.leader] = true;
  while (!frontier.empty()) {
    const RobotIndex robot = frontier.back();
    frontier.pop_back();
    for (RobotIndex other = 0; other < spec.robot_count(); ++other) {
      if (!reached[other] && spec.linked(robot, other)) {
        reached[other] = true;
        frontier.push_back(other);
      }
    }
  }
  for (RobotIndex robot = 0; robot < spec.robot_count(); ++robot) {
    if (!reached[robot]) {
      ctx.fail(where, key, "robot '" + spec.robot_names[robot] + "' is not linked to the leader");
    }
  }
}

void read_formation(const Context& ctx, const YAML::Node& node, FormationConfig* config) {
  if (!node.IsDefined()) ctx.fail(node, "formation", "missing (robots, leader, links)");
  MapReader formation(ctx, node, "formation");
  FormationSpec& spec = config->formation;

  const YAML::Node robots = formation.child("robots");
  if (!robots.IsSequence() || robots.size() < 2) {
    ctx.fail(robots.IsDefined() ? robots : node, "formation.robots",
             "expected a list of at least two robot names, got " + describe(robots));
  }
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const std::string key = "formation.robots[" + std::to_string(k) + "]";
    const std::string name = read_string(ctx, robots[k], key);
    if (spec.find_robot(name)) ctx.fail(robots[k], key, "duplicate robot name '" + name + "'");
    spec.robot_names.push_back(name);
  }

  const YAML::Node leader = formation.child("leader");
  if (!leader.IsDefined()) ctx.fail(node, "formation.leader", "missing");
  spec.leader = read_robot_name(ctx, spec, leader, "formation.leader");

  spec.angle_reference = formation.choice<AngleReference>(
      "angle_reference", AngleReference::kLeaderHeading,
      {{"leader_heading", AngleReference::kLeaderHeading}, {"world", AngleReference::kWorld}});

  if (formation.has("shape")) {
    const YAML::Node shape_node = formation.child("shape");
    MapReader shape(ctx, shape_node, "formation.shape");
    config->shape_offsets_leader_m.assign(spec.robot_count(), Eigen::Vector2d::Zero());
    for (RobotIndex k = 0; k < spec.robot_count(); ++k) {
      const std::string& name = spec.robot_names[k];
      if (!shape.has(name)) ctx.fail(shape_node, shape.key_path(name), "missing offset of robot");
      config->shape_offsets_leader_m[k] = read_point(ctx, shape.child(name), shape.key_path(name));
    }
    shape.finish();
    if (config->shape_offsets_leader_m[spec.leader].norm() > 1e-9) {
      const std::string key = shape.key_path(spec.robot_names[spec.leader]);
      ctx.fail(shape_node[spec.robot_names[spec.leader]], key,
               "the leader's offset in its own frame must be [0, 0]");
    }
  }

  read_links(ctx, formation, config);
  check_connected(ctx, formation.child("links"), "formation.links", spec);
  formation.finish();
}

// ---------------------------------------------------------------------------------------
// Option sections. The fallback of every key is the default of its struct.

void read_gains(const Context& ctx, const YAML::Node& node, StructureGains* gains) {
  MapReader r(ctx, node, "gains");
  gains->spring_stiffness_N_per_m =
      r.real("spring_stiffness_N_per_m", gains->spring_stiffness_N_per_m, non_negative());
  gains->link_damping_Ns_per_m =
      r.real("link_damping_Ns_per_m", gains->link_damping_Ns_per_m, non_negative());
  gains->torsional_stiffness_Nm_per_rad = r.real(
      "torsional_stiffness_Nm_per_rad", gains->torsional_stiffness_Nm_per_rad, non_negative());
  gains->body_damping_Ns_per_m =
      r.real("body_damping_Ns_per_m", gains->body_damping_Ns_per_m, non_negative());
  gains->max_link_force_N = r.real("max_link_force_N", gains->max_link_force_N, positive());
  r.finish();
}

void read_scan(const Context& ctx, const YAML::Node& node, ScanPipelineOptions* scan) {
  MapReader r(ctx, node, "scan");
  scan->security_distance_m = r.real("security_distance_m", scan->security_distance_m, positive());

  MapReader f(ctx, r.child("outlier_filter"), "scan.outlier_filter");
  OutlierFilterOptions& filter = scan->outlier_filter;
  filter.kind = f.choice<OutlierFilterKind>("kind", filter.kind,
                                            {{"none", OutlierFilterKind::kNone},
                                             {"radius", OutlierFilterKind::kRadius},
                                             {"statistical", OutlierFilterKind::kStatistical}});
  filter.radius_m = f.real("radius_m", filter.radius_m, positive());
  filter.min_neighbors = f.integer("min_neighbors", filter.min_neighbors, 1);
  filter.mean_k = f.integer("mean_k", filter.mean_k, 1);
  filter.stddev_multiplier = f.real("stddev_multiplier", filter.stddev_multiplier, positive());
  f.finish();

  MapReader s(ctx, r.child("segmentation"), "scan.segmentation");
  SplitAndMergeOptions& seg = scan->segmentation;
  seg.split_distance_m = s.real("split_distance_m", seg.split_distance_m, positive());
  seg.max_point_gap_m = s.real("max_point_gap_m", seg.max_point_gap_m, positive());
  seg.min_points = s.integer("min_points", seg.min_points, 2);
  seg.merge_max_angle_rad =
      s.angle_deg("merge_max_angle_deg", seg.merge_max_angle_rad, between(0.0, 90.0));
  seg.merge_max_distance_m = s.real("merge_max_distance_m", seg.merge_max_distance_m, positive());
  s.finish();
  r.finish();
}

void read_environment(const Context& ctx, const YAML::Node& node, EnvironmentForceOptions* env) {
  MapReader r(ctx, node, "environment");
  env->repulsion_gain_Nm2 = r.real("repulsion_gain_Nm2", env->repulsion_gain_Nm2, non_negative());
  env->corridor_angle_threshold_rad = r.angle_deg(
      "corridor_angle_threshold_deg", env->corridor_angle_threshold_rad, between(0.0, 90.0));
  env->influence_zone_margin_m =
      r.real("influence_zone_margin_m", env->influence_zone_margin_m, non_negative());
  env->endpoint_repulsion = r.boolean("endpoint_repulsion", env->endpoint_repulsion);
  env->endpoint_max_angle_rad = r.angle_deg("endpoint_max_angle_deg", env->endpoint_max_angle_rad, between(0.0, 90.0));
  env->max_segment_force_N = r.real("max_segment_force_N", env->max_segment_force_N, positive());
  env->max_environment_force_N =
      r.real("max_environment_force_N", env->max_environment_force_N, positive());
  r.finish();
}

void read_dynamics(const Context& ctx, const YAML::Node& node, MotionModelParameters* m) {
  MapReader r(ctx, node, "robot.dynamics");
  m->mass_kg = r.real("mass_kg", m->mass_kg, positive());
  m->wheel_radius_m = r.real("wheel_radius_m", m->wheel_radius_m, positive());
  m->half_track_m = r.real("half_track_m", m->half_track_m, positive());
  m->moment_arm_m = r.real("moment_arm_m", m->moment_arm_m, positive());
  m->viscous_friction_Ns = r.real("viscous_friction_Ns", m->viscous_friction_Ns, positive());
  m->inertial_coefficient_per_m2 =
      r.real("inertial_coefficient_per_m2", m->inertial_coefficient_per_m2, positive());
  r.finish();
}

void read_limits(const Context& ctx, const YAML::Node& node, MotionLimits* l) {
  MapReader r(ctx, node, "robot.limits");
  l->max_forward_mps = r.real("max_forward_mps", l->max_forward_mps, positive());
  l->max_reverse_mps = r.real("max_reverse_mps", l->max_reverse_mps, non_negative());
  l->max_angular_radps = r.angle_deg("max_angular_deg_per_s", l->max_angular_radps, positive());
  l->max_linear_accel_mps2 = r.real("max_linear_accel_mps2", l->max_linear_accel_mps2, positive());
  l->max_angular_accel_radps2 =
      r.angle_deg("max_angular_accel_deg_per_s2", l->max_angular_accel_radps2, positive());
  l->deadband_linear_mps = r.real("deadband_linear_mps", l->deadband_linear_mps, non_negative());
  l->deadband_angular_radps =
      r.angle_deg("deadband_angular_deg_per_s", l->deadband_angular_radps, non_negative());
  r.finish();
  if (l->deadband_linear_mps >= l->max_forward_mps) {
    ctx.fail(node["deadband_linear_mps"], "robot.limits.deadband_linear_mps",
             "must be below max_forward_mps, or the robot can never move");
  }
}

void read_robot(const Context& ctx, const YAML::Node& node, RobotModel* robot) {
  MapReader r(ctx, node, "robot");
  MapReader f(ctx, r.child("footprint"), "robot.footprint");
  robot->footprint.length_m = f.real("length_m", robot->footprint.length_m, positive());
  robot->footprint.width_m = f.real("width_m", robot->footprint.width_m, positive());
  f.finish();
  robot->actuator_time_constant_s =
      r.real("actuator_time_constant_s", robot->actuator_time_constant_s, non_negative());
  robot->command_latency_s = r.real("command_latency_s", robot->command_latency_s, non_negative());
  read_dynamics(ctx, r.child("dynamics"), &robot->dynamics);
  read_limits(ctx, r.child("limits"), &robot->limits);
  r.finish();
}

void read_inputs(const Context& ctx, const YAML::Node& node, InputCheckOptions* c) {
  MapReader r(ctx, node, "controller.inputs");
  c->teammate_timeout_s = r.real("teammate_timeout_s", c->teammate_timeout_s, positive());
  c->scan_timeout_s = r.real("scan_timeout_s", c->scan_timeout_s, positive());
  c->stale_teammate_policy = r.choice<StaleTeammatePolicy>(
      "stale_teammate_policy", c->stale_teammate_policy,
      {{"brake", StaleTeammatePolicy::kBrake}, {"drop_links", StaleTeammatePolicy::kDropLinks}});
  r.finish();
}

void read_link_detour(const Context& ctx, const YAML::Node& node, LinkDetourOptions* d) {
  MapReader r(ctx, node, "controller.link_detour");
  d->enabled = r.boolean("enabled", d->enabled);
  d->trail_spacing_m = r.real("trail_spacing_m", d->trail_spacing_m, positive());
  d->trail_length_m = r.real("trail_length_m", d->trail_length_m, greater_than(d->trail_spacing_m));
  r.finish();
}

void read_turn_round(const Context& ctx, const YAML::Node& node, TurnRoundOptions* t) {
  MapReader r(ctx, node, "controller.turn_round");
  t->enabled = r.boolean("enabled", t->enabled);
  t->behind_deg = r.real("behind_deg", t->behind_deg, strictly_between(90.0, 180.0));
  t->after_s = r.real("after_s", t->after_s, positive());
  t->min_force_fraction = r.real("min_force_fraction", t->min_force_fraction, between(0.0, 1.0));
  r.finish();
}

void read_governor(const Context& ctx, const YAML::Node& node, SafetyGovernorOptions* g) {
  MapReader r(ctx, node, "controller.governor");
  MapReader b(ctx, r.child("braking_limit"), "controller.governor.braking_limit");
  BrakingLimitOptions& braking = g->braking_limit;
  braking.enabled = b.boolean("enabled", braking.enabled);
  braking.stop_margin_m = b.real("stop_margin_m", braking.stop_margin_m, non_negative());
  braking.teammate_position_sigmas = b.real("teammate_position_sigmas", braking.teammate_position_sigmas, non_negative());
  braking.return_memory_s = b.real("return_memory_s", braking.return_memory_s, non_negative());
  b.finish();

  MapReader w(ctx, r.child("give_way"), "controller.governor.give_way");
  GiveWayOptions& give_way = g->give_way;
  give_way.enabled = w.boolean("enabled", give_way.enabled);
  give_way.along_m = w.real("along_m", give_way.along_m, positive());
  give_way.side_m = w.real("side_m", give_way.side_m, positive());
  give_way.speed_mps = w.real("speed_mps", give_way.speed_mps, non_negative());
  w.finish();

  MapReader s(ctx, r.child("stall_relief"), "controller.governor.stall_relief");
  StallReliefOptions& stall = g->stall_relief;
  stall.enabled = s.boolean("enabled", stall.enabled);
  stall.stall_time_s = s.real("stall_time_s", stall.stall_time_s, positive());
  stall.stall_distance_m = s.real("stall_distance_m", stall.stall_distance_m, positive());
  stall.release_distance_m = s.real("release_distance_m", stall.release_distance_m, positive());
  stall.back_off = s.boolean("back_off", stall.back_off);
  stall.back_off_distance_m = s.real("back_off_distance_m", stall.back_off_distance_m, positive());
  stall.back_off_speed_mps = s.real("back_off_speed_mps", stall.back_off_speed_mps, positive());
  s.finish();
  r.finish();
}

void read_controller(const Context& ctx, const YAML::Node& node, ControllerOptions* c) {
  MapReader r(ctx, node, "controller");
  c->control_period_s = r.real("control_period_s", c->control_period_s, positive());
  c->max_total_force_N = r.real("max_total_force_N", c->max_total_force_N, positive());
  c->drive_backward = r.boolean("drive_backward", c->drive_backward);
  read_inputs(ctx, r.child("inputs"), &c->inputs);
  read_link_detour(ctx, r.child("link_detour"), &c->link_detour);
  read_turn_round(ctx, r.child("turn_round"), &c->turn_round);
  read_governor(ctx, r.child("governor"), &c->governor);
  r.finish();
}

void read_attraction(const Context& ctx, const YAML::Node& node, StraightLineAttractionOptions* a) {
  MapReader r(ctx, node, "attraction");
  a->gain_N_per_m = r.real("gain_N_per_m", a->gain_N_per_m, positive());
  a->max_force_N = r.real("max_force_N", a->max_force_N, positive());
  a->goal_tolerance_m = r.real("goal_tolerance_m", a->goal_tolerance_m, positive());
  r.finish();
}

void read_inflation(const Context& ctx, const YAML::Node& node, const std::string& where, PlannerInflationOptions* i) {
  MapReader r(ctx, node, where);
  i->lethal_margin_m = r.real("lethal_margin_m", i->lethal_margin_m, non_negative());
  i->cost_radius_m = r.real("cost_radius_m", i->cost_radius_m, non_negative());
  i->cost_scale = r.real("cost_scale", i->cost_scale, non_negative());
  i->cost_decay_per_m = r.real("cost_decay_per_m", i->cost_decay_per_m, non_negative());
  r.finish();
}

void read_planner(const Context& ctx, const YAML::Node& node, const RobotModel& robot, PlannerReactorOptions* p) {
  MapReader r(ctx, node, "planner");
  read_inflation(ctx, r.child("global_inflation"), "planner.global_inflation", &p->global_inflation);
  p->prior_wall_tolerance_m = r.real("prior_wall_tolerance_m", p->prior_wall_tolerance_m, non_negative());
  p->global_map_range_m = r.real("global_map_range_m", p->global_map_range_m, positive());
  p->estar.exact_seed_radius_cells = r.real("exact_seed_radius_cells", p->estar.exact_seed_radius_cells, non_negative());
  p->local_window_cells = r.integer("local_window_cells", p->local_window_cells, 16);
  p->local_resolution_m = r.real("local_resolution_m", p->local_resolution_m, positive());
  read_inflation(ctx, r.child("local_inflation"), "planner.local_inflation", &p->local_inflation);
  p->recentre_distance_m = r.real("recentre_distance_m", p->recentre_distance_m, positive());
  p->local_goal_margin_m = r.real("local_goal_margin_m", p->local_goal_margin_m, non_negative());
  p->local_goal_shift_m = r.real("local_goal_shift_m", p->local_goal_shift_m, positive());
  p->lookahead_m = r.real("lookahead_m", p->lookahead_m, positive());
  p->max_force_N = r.real("max_force_N", p->max_force_N, positive());
  p->turn_gain = r.real("turn_gain", p->turn_gain, between(0.0, 1.0));
  p->slow_down_distance_m = r.real("slow_down_distance_m", p->slow_down_distance_m, positive());
  p->slow_down_min_fraction = r.real("slow_down_min_fraction", p->slow_down_min_fraction, between(0.0, 1.0));
  p->goal_tolerance_m = r.real("goal_tolerance_m", p->goal_tolerance_m, positive());
  p->stuck_time_s = r.real("stuck_time_s", p->stuck_time_s, positive());
  p->stuck_distance_m = r.real("stuck_distance_m", p->stuck_distance_m, positive());

  const YAML::Node nd_node = r.child("nd");
  MapReader nd(ctx, nd_node, "planner.nd");
  NearnessDiagramOptions& o = p->nd;
  o.sector_count = nd.integer("sector_count", o.sector_count, 8);
  o.security_distance_m = nd.real("security_distance_m", o.security_distance_m, positive());
  o.discontinuity_m = nd.real("discontinuity_m", o.discontinuity_m, positive());
  o.max_range_m = nd.real("max_range_m", o.max_range_m, positive());
  nd.finish();
  if (o.discontinuity_m <= robot.footprint.width_m) {
    ctx.fail(nd_node["discontinuity_m"], "planner.nd.discontinuity_m",
             "must exceed the robot's width (robot.footprint.width_m), or no gap lets it through");
  }
  const double half_window_m = 0.5 * p->local_window_cells * p->local_resolution_m;
  if (p->local_goal_margin_m >= half_window_m) {
    ctx.fail(node["local_goal_margin_m"], "planner.local_goal_margin_m",
             "must be below half the local window (" + std::to_string(half_window_m) + " m)");
  }
  r.finish();
}

// Keys of earlier versions of the format, and where they live now: a config written for
// one is refused with the new place named rather than as an unknown key.
void refuse_moved_keys(const Context& ctx, const YAML::Node& root) {
  static constexpr const char* kGiveWayAlong = "controller.governor.give_way.along_m (as far ahead as behind)";
  static constexpr const char* kGiveWayBehind =
      "robot.footprint (the follower behind gives way; level within half the footprint's length, the one listed "
      "later)";
  static const std::pair<const char*, const char*> kMoved[] = {
      {"motion_model", "robot.dynamics"},
      {"motion_limits", "robot.limits"},
      {"controller.footprint_length_m", "robot.footprint.length_m"},
      {"controller.footprint_width_m", "robot.footprint.width_m"},
      {"controller.actuator_time_constant_s", "robot.actuator_time_constant_s"},
      {"controller.teammate_timeout_s", "controller.inputs.teammate_timeout_s"},
      {"controller.scan_timeout_s", "controller.inputs.scan_timeout_s"},
      {"controller.stale_teammate_policy", "controller.inputs.stale_teammate_policy"},
      {"controller.braking_limit", "controller.governor.braking_limit.enabled"},
      {"controller.stop_margin_m", "controller.governor.braking_limit.stop_margin_m"},
      {"controller.teammate_position_sigmas", "controller.governor.braking_limit.teammate_position_sigmas"},
      {"controller.return_memory_s", "controller.governor.braking_limit.return_memory_s"},
      {"controller.give_way", "controller.governor.give_way.enabled"},
      {"controller.give_way_ahead_m", kGiveWayAlong},
      {"controller.governor.give_way.ahead_m", kGiveWayAlong},
      {"controller.give_way_behind_m", kGiveWayBehind},
      {"controller.governor.give_way.behind_m", kGiveWayBehind},
      {"controller.give_way_side_m", "controller.governor.give_way.side_m"},
      {"controller.give_way_speed_mps", "controller.governor.give_way.speed_mps"},
      {"controller.stall_relief", "controller.governor.stall_relief.enabled"},
      {"controller.stall_time_s", "controller.governor.stall_relief.stall_time_s"},
      {"controller.stall_distance_m", "controller.governor.stall_relief.stall_distance_m"},
      {"controller.stall_release_distance_m", "controller.governor.stall_relief.release_distance_m"},
      {"controller.stall_back_off", "controller.governor.stall_relief.back_off"},
      {"controller.stall_back_off_distance_m", "controller.governor.stall_relief.back_off_distance_m"},
      {"controller.stall_back_off_speed_mps", "controller.governor.stall_relief.back_off_speed_mps"},
      {"planner.global_inflation_radius_m",
       "planner.global_inflation.lethal_margin_m (blocked within robot.footprint's inscribed radius plus it)"},
      {"planner.local_inflation_radius_m",
       "planner.local_inflation.lethal_margin_m (blocked within robot.footprint's inscribed radius plus it)"},
      {"planner.nd.front_m", "robot.footprint (ND keeps the robot's own footprint clear)"},
      {"planner.nd.back_m", "robot.footprint (ND keeps the robot's own footprint clear)"},
      {"planner.nd.half_width_m", "robot.footprint (ND keeps the robot's own footprint clear)"},
  };
  for (const auto& [old_key, new_key] : kMoved) {
    // Walk the dotted path through maps only; read through const nodes, which add nothing.
    YAML::Node node;
    node.reset(root);
    std::string rest = old_key;
    bool found = true;
    while (found) {
      const std::size_t dot = rest.find('.');
      const std::string part = rest.substr(0, dot);
      const YAML::Node& map = node;
      found = map.IsMap() && map[part].IsDefined();
      if (!found) break;
      node.reset(map[part]);
      if (dot == std::string::npos) break;
      rest = rest.substr(dot + 1);
    }
    if (found) ctx.fail(node, old_key, std::string("moved: write it as ") + new_key);
  }
}

}  // namespace

FormationConfig parse_formation_config(const std::string& yaml_text, const std::string& source_name) {
  const Context ctx(source_name);
  const YAML::Node root = parse_yaml_map(yaml_text, source_name);
  FormationConfig config;
  MapReader top(ctx, root, "");
  read_formation(ctx, top.child("formation"), &config);
  refuse_moved_keys(ctx, root);
  read_robot(ctx, top.child("robot"), &config.robot);
  read_gains(ctx, top.child("gains"), &config.gains);
  read_scan(ctx, top.child("scan"), &config.scan);
  read_environment(ctx, top.child("environment"), &config.environment);
  read_controller(ctx, top.child("controller"), &config.controller);
  read_attraction(ctx, top.child("attraction"), &config.attraction);
  read_planner(ctx, top.child("planner"), config.robot, &config.planner);
  // ND keeps the robot's own footprint clear.
  config.planner.nd.footprint = config.robot.footprint;
  top.finish();
  return config;
}

FormationConfig load_formation_config(const std::string& path) {
  return parse_formation_config(read_text_file(path), path);
}

}  // namespace formation
