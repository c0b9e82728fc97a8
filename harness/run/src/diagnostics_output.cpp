#include "harness/run/diagnostics_output.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace harness {
namespace {

// Appends formatted text to `out`, however long it comes out.
template <typename... Args>
void append(std::string* out, const char* format, Args... args) {
  char buffer[160];
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  if (n < 0) throw std::runtime_error("diagnostics.jsonl: a value could not be formatted");
  if (static_cast<std::size_t>(n) < sizeof buffer) {
    out->append(buffer, static_cast<std::size_t>(n));
    return;
  }
  const std::size_t at = out->size();
  out->resize(at + static_cast<std::size_t>(n) + 1);
  std::snprintf(&(*out)[at], static_cast<std::size_t>(n) + 1, format, args...);
  out->resize(at + static_cast<std::size_t>(n));
}

void append_quoted(std::string* out, const std::string& text) {
  out->push_back('"');
  for (const char c : text) {
    if (c == '"' || c == '\\') out->push_back('\\');
    out->push_back(c);
  }
  out->push_back('"');
}

void append_vector(std::string* out, const char* key, const Eigen::Vector2d& v) {
  append(out, ",\"%s\":[%.3f,%.3f]", key, v.x(), v.y());
}

void append_points(std::string* out, const std::vector<Eigen::Vector2d>& points) {
  out->push_back('[');
  for (std::size_t k = 0; k < points.size(); ++k) append(out, k == 0 ? "%.3f,%.3f" : ",%.3f,%.3f", points[k].x(), points[k].y());
  out->push_back(']');
}

std::string header_line(const Scenario& scenario) {
  const formation::FormationSpec& spec = scenario.formation.formation;
  const formation::Footprint& footprint = scenario.formation.robot.footprint;
  std::string line;
  append(&line, "{\"record\":\"header\",\"format\":%d,\"robots\":[", kDiagnosticsFormat);
  for (std::size_t k = 0; k < spec.robot_count(); ++k) {
    if (k > 0) line.push_back(',');
    append_quoted(&line, spec.robot_names[k]);
  }
  line += "],\"leader\":";
  append_quoted(&line, spec.robot_names[spec.leader]);
  append(&line, ",\"footprint_m\":{\"length\":%.3f,\"width\":%.3f},\"links\":[", footprint.length_m, footprint.width_m);
  for (std::size_t k = 0; k < spec.linear_links.size(); ++k) {
    const formation::LinearLink& link = spec.linear_links[k];
    if (k > 0) line.push_back(',');
    line += "{\"a\":";
    append_quoted(&line, spec.robot_names[link.a]);
    line += ",\"b\":";
    append_quoted(&line, spec.robot_names[link.b]);
    append(&line, ",\"rest_distance_m\":%.3f}", link.rest_distance_m);
  }
  append(&line, "],\"goal_world_m\":[%.3f,%.3f],\"control_period_s\":%.3f,\"person_radius_m\":%.3f}\n",
         scenario.goal_world_m.x(), scenario.goal_world_m.y(), scenario.control_period_s,
         scenario.people.empty() ? 0.0 : scenario.people.front().radius_m);
  return line;
}

void append_plan(std::string* out, const PlanRecord& plan) {
  append(out, "{\"record\":\"plan\",\"t\":%.3f,\"replans\":%zu,\"path_world_m\":", plan.time_s, plan.replans);
  append_points(out, plan.global_path_world_m);
  *out += "}\n";
}

void append_people(std::string* out, const PeopleSample& people) {
  append(out, "{\"record\":\"people\",\"t\":%.3f,\"positions_world_m\":", people.time_s);
  append_points(out, people.positions_world_m);
  *out += "}\n";
}

void append_cycle(std::string* out, const RobotCycleRecord& r, const std::vector<std::string>& names) {
  append(out, "{\"record\":\"cycle\",\"t\":%.3f,\"robot\":", r.time_s);
  append_quoted(out, names[r.robot]);
  append(out, ",\"safe_stop\":\"%s\",\"giving_way\":%d,\"stall_relief\":%d,\"turning_round\":%d",
         formation::to_string(r.safe_stop), r.giving_way ? 1 : 0, r.stall_relief ? 1 : 0, r.turning_round ? 1 : 0);
  append_vector(out, "structure_world_N", r.structure_world_N);
  append_vector(out, "environment_world_N", r.environment_world_N);
  append_vector(out, "attraction_world_N", r.attraction_world_N);
  append_vector(out, "total_world_N", r.total_world_N);
  // JSON has no infinity: an unbounded way or turn is null.
  const auto append_bound = [&](const char* key, double value) {
    if (std::isfinite(value)) {
      append(out, ",\"%s\":%.3f", key, value);
    } else {
      append(out, ",\"%s\":null", key);
    }
  };
  append_bound("free_distance_ahead_m", r.free_distance_ahead_m);
  append_bound("free_turn_left_rad", r.free_turn_left_rad);
  append_bound("free_turn_right_rad", r.free_turn_right_rad);
  append(out, ",\"sweep_limited\":%d", r.sweep_limited ? 1 : 0);
  *out += ",\"returns_robot_m\":";
  append_points(out, r.returns_robot_m);
  *out += ",\"segments_robot_m\":[";
  for (std::size_t k = 0; k < r.segments_robot_m.size(); ++k) {
    const formation::LineSegment& s = r.segments_robot_m[k];
    append(out, k == 0 ? "[%.3f,%.3f,%.3f,%.3f]" : ",[%.3f,%.3f,%.3f,%.3f]", s.start_m.x(), s.start_m.y(), s.end_m.x(),
           s.end_m.y());
  }
  *out += "]}\n";
}

}  // namespace

void write_diagnostics_jsonl(const Scenario& scenario, const RunResult& result, const std::string& path) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot be written");
  std::string text = header_line(scenario);
  const std::vector<std::string>& names = scenario.formation.formation.robot_names;
  // Three time-ordered streams, merged: at one time the plans come first, then people, then robots.
  std::size_t plan = 0, people = 0;
  const auto flush_until = [&](double time_s) {
    for (; plan < result.plans.size() && result.plans[plan].time_s <= time_s; ++plan) append_plan(&text, result.plans[plan]);
    for (; people < result.people.size() && result.people[people].time_s <= time_s; ++people) {
      append_people(&text, result.people[people]);
    }
  };
  for (const RobotCycleRecord& record : result.robot_cycles) {
    flush_until(record.time_s);
    append_cycle(&text, record, names);
    if (text.size() > (1u << 20)) {
      file << text;
      text.clear();
    }
  }
  flush_until(result.sim_time_s);
  file << text;
  if (!file) throw std::runtime_error(path + ": writing failed");
}

}  // namespace harness
