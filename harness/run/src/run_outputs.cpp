#include "harness/run/run_outputs.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "formation/config/config_error.h"
#include "harness/run/experiment_runner.h"

namespace harness {
namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot be written");
  return out;
}

// JSON has no infinity: an unbounded clearance (no wall in the map) is written as null.
nlohmann::ordered_json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void write_trajectory_csv(const RunResult& result, const std::vector<std::string>& robot_names,
                          const std::string& path) {
  std::ofstream out = open_for_writing(path);
  out << kTrajectoryCsvHeader << "\n";
  char line[512];
  for (const TrajectorySample& s : result.trajectory) {
    std::snprintf(line, sizeof line, "%.3f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d\n", s.time_s,
                  robot_names[s.robot].c_str(), s.pose.translation_m.x(), s.pose.translation_m.y(), s.pose.heading_rad,
                  s.commanded.linear_mps, s.commanded.angular_radps, s.actual.linear_mps, s.actual.angular_radps,
                  s.clearance_m, s.force_N, s.in_deadband ? 1 : 0);
    out << line;
  }
  if (!out) throw std::runtime_error(path + ": writing failed");
}

void write_metrics_json(const RunResult& r, const std::string& path) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["scenario_file"] = r.scenario_file;
  j["map"] = {{"image", r.map_image},
              {"resolution_m", r.map_resolution_m},
              {"origin_m", {r.map_origin_m.x(), r.map_origin_m.y()}}};
  j["seed"] = r.seed;
  j["verified"] = r.verified;
  j["verification"] = !r.verified ? "off" : r.verified_exhaustively ? "exhaustive" : "bounded";
  j["collision_free"] = r.verified ? nlohmann::ordered_json(r.collision_free) : nlohmann::ordered_json(nullptr);
  j["goal_reached"] = r.goal_reached;
  j["outcome"] = to_string(r.outcome);
  j["time_to_goal_s"] = r.goal_reached ? nlohmann::ordered_json(r.time_to_goal_s) : nlohmann::ordered_json(nullptr);
  j["leader_status"] = formation::to_string(r.leader_status);
  j["collision"] = r.collision_description;
  if (!r.collision_free) {
    j["collision_at"] = {{"time_s", r.collision_time_s}, {"x_m", r.collision_where_m.x()}, {"y_m", r.collision_where_m.y()}};
  } else {
    j["collision_at"] = nullptr;
  }
  if (r.leader_blockage) {
    const formation::PlanBlockage& b = *r.leader_blockage;
    j["planner_blockage"] = {{"kind", formation::to_string(b.kind)},
                             {"blocks_plan", b.blocks_plan},
                             {"from_m", {b.from_world_m.x(), b.from_world_m.y()}},
                             {"where_m", {b.where_world_m.x(), b.where_world_m.y()}},
                             {"gap_width_m", b.gap_width_m},
                             {"clearance_m", b.clearance_m},
                             {"inflation_radius_m", b.inflation_radius_m},
                             {"needed_width_m", b.needed_width_m},
                             {"region_min_m", {b.region_min_world_m.x(), b.region_min_world_m.y()}},
                             {"region_max_m", {b.region_max_world_m.x(), b.region_max_world_m.y()}},
                             {"description", formation::describe(b)}};
  } else {
    j["planner_blockage"] = nullptr;
  }
  j["min_clearance_m"] = finite_or_null(r.min_clearance_m);
  j["min_clearance_at"] = {{"robot", r.min_clearance_robot},
                           {"time_s", r.min_clearance_time_s},
                           {"x_m", r.min_clearance_where_m.x()},
                           {"y_m", r.min_clearance_where_m.y()}};
  j["min_inter_robot_distance_m"] = finite_or_null(r.min_inter_robot_distance_m);
  j["formation_error_rms_m"] = r.formation_error_rms_m;
  j["formation_error_final_m"] = r.formation_error_final_m;
  j["replans"] = r.replans;
  j["control_cycles"] = r.control_cycles;
  j["physics_steps"] = r.physics_steps;
  j["sim_time_s"] = r.sim_time_s;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const RobotFigures& f : r.robots) {
    robots.push_back({{"name", f.name},
                      {"path_length_m", f.path_length_m},
                      {"max_v_mps", f.max_v_mps},
                      {"max_w_radps", f.max_w_radps},
                      {"min_clearance_m", finite_or_null(f.min_clearance_m)}});
  }
  j["robots"] = robots;
  // Wall-clock figures last: the only ones that differ between identical runs.
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor;
  j["max_control_cycle_compute_s"] = r.max_control_cycle_compute_s;
  std::ofstream out = open_for_writing(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path + ": writing failed");
}

RecordedRun read_metrics_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw formation::ConfigError(path, "<file>", "cannot be read");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw formation::ConfigError(path, "<json>", std::string("not valid JSON: ") + e.what());
  }
  RecordedRun run;
  if (!j.contains("scenario_file") || !j["scenario_file"].is_string()) {
    throw formation::ConfigError(path, "scenario_file", "missing or not a string");
  }
  if (!j.contains("collision_free") || !(j["collision_free"].is_boolean() || j["collision_free"].is_null())) {
    throw formation::ConfigError(path, "collision_free", "missing, or not true, false or null (unverified)");
  }
  run.scenario_file = j["scenario_file"].get<std::string>();
  run.collision_free = j["collision_free"].is_boolean() && j["collision_free"].get<bool>();
  try {
    if (j.contains("seed")) run.seed = j["seed"].get<std::uint64_t>();
    if (j.contains("collision") && j["collision"].is_string()) run.collision = j["collision"].get<std::string>();
    const auto distance = [&](const char* key) {
      if (!j.contains(key) || j[key].is_null()) return std::numeric_limits<double>::infinity();
      return j[key].get<double>();
    };
    run.min_clearance_m = distance("min_clearance_m");
    run.min_inter_robot_distance_m = distance("min_inter_robot_distance_m");
  } catch (const nlohmann::json::exception& e) {
    throw formation::ConfigError(path, "<json>", std::string("a field has the wrong type: ") + e.what());
  }
  return run;
}

}  // namespace harness
