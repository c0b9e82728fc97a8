#include "harness/observe/observations_output.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/observe/observe_run.h"
#include "harness/run/experiment_runner.h"

namespace harness {
namespace {

nlohmann::ordered_json observations_json(const std::vector<Observation>& observations) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Observation& o : observations) {
    nlohmann::ordered_json figures = nlohmann::ordered_json::object();
    for (const Figure& f : o.figures) figures[f.name] = {{"value", f.value}, {"unit", f.unit}};
    list.push_back({{"id", o.id}, {"claim", o.claim}, {"holds", o.holds}, {"figures", figures}});
  }
  return list;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot be written");
  out << text;
  if (!out) throw std::runtime_error(path + ": writing failed");
}

std::string figure_text(const Figure& f) {
  char text[128];
  std::snprintf(text, sizeof text, "%s %.4g%s%s", f.name.c_str(), f.value, f.unit.empty() ? "" : " ", f.unit.c_str());
  return text;
}

std::string figures_text(const Observation& o) {
  std::string text;
  for (const Figure& f : o.figures) text += (text.empty() ? "" : ", ") + figure_text(f);
  return text;
}

}  // namespace

void write_observations_json(const std::vector<Observation>& observations, const std::string& path) {
  nlohmann::ordered_json j;
  j["all_hold"] = all_hold(observations);
  j["observations"] = observations_json(observations);
  write_text(path, j.dump(2) + "\n");
}

std::string observations_text(const std::vector<Observation>& observations) {
  std::string text;
  for (const Observation& o : observations) {
    text += std::string(o.holds ? "[holds]          " : "[NOT REPRODUCED] ") + o.id + ": " + figures_text(o) + "\n";
  }
  return text;
}

void write_reproduction_summary(const std::vector<ExperimentReport>& experiments, const std::string& out_dir) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  bool every = !experiments.empty();
  std::string md = "# Reproduction of the paper's experiments\n\n";
  md += "| experiment | collision-free | goal reached | time [s] | min clearance [m] | max cycle compute [ms] | "
        "observations holding |\n|---|---|---|---|---|---|---|\n";
  std::string details;
  for (const ExperimentReport& e : experiments) {
    const RunResult& r = *e.result;
    const bool holds = all_hold(e.observations);
    every = every && holds;
    std::size_t holding = 0;
    for (const Observation& o : e.observations) holding += o.holds ? 1 : 0;
    const double clearance = std::isfinite(r.min_clearance_m) ? r.min_clearance_m : -1.0;
    rows.push_back({{"experiment", r.scenario},
                    {"scenario_file", e.scenario_file},
                    {"run_dir", e.run_dir},
                    {"seed", r.seed},
                    {"outcome", to_string(r.outcome)},
                    {"collision_free", r.verified && r.collision_free},
                    {"goal_reached", r.goal_reached},
                    {"time_to_goal_s", r.goal_reached ? nlohmann::ordered_json(r.time_to_goal_s) : nlohmann::ordered_json(nullptr)},
                    {"sim_time_s", r.sim_time_s},
                    {"min_clearance_m", clearance},
                    {"max_control_cycle_compute_ms", 1000.0 * r.max_control_cycle_compute_s},
                    {"all_hold", holds},
                    {"observations", observations_json(e.observations)}});
    char line[512];
    std::snprintf(line, sizeof line, "| [%s](%s/report.md) | %s | %s | %s | %.3f | %.1f | %zu of %zu |\n", r.scenario.c_str(),
                  e.run_dir.c_str(), r.verified && r.collision_free ? "yes" : "**no**", r.goal_reached ? "yes" : "**no**",
                  r.goal_reached ? std::to_string(static_cast<int>(std::lround(r.time_to_goal_s))).c_str() : "-",
                  clearance, 1000.0 * r.max_control_cycle_compute_s, holding, e.observations.size());
    md += line;
    details += "\n## " + r.scenario + "\n\n`" + e.scenario_file + "`, seed " + std::to_string(r.seed) + ", outcome " +
               to_string(r.outcome) + ".\n\n| observation | verdict | figures |\n|---|---|---|\n";
    for (const Observation& o : e.observations) {
      details += "| " + o.claim + " | " + (o.holds ? "holds" : "**not reproduced**") + " | " + figures_text(o) + " |\n";
    }
  }
  md += "\n" + std::string(every ? "Every observation holds.\n" : "**Not every observation holds**: see below.\n") + details;
  nlohmann::ordered_json j;
  j["all_hold"] = every;
  j["experiments"] = rows;
  write_text(out_dir + "/summary.json", j.dump(2) + "\n");
  write_text(out_dir + "/summary.md", md);
}

}  // namespace harness
