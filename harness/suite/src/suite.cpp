#include "harness/suite/suite.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/run/experiment_runner.h"
#include "harness/run/motion_figures.h"
#include "harness/run/parallel_runs.h"

namespace harness {
namespace {

// The case's leader alone: the same robot, options and budget, with no teammate.
Scenario leader_alone(const Scenario& s) {
  Scenario alone = s;
  formation::FormationConfig& config = alone.formation;
  const formation::RobotIndex leader = config.formation.leader;
  config.formation.robot_names = {config.formation.robot_names[leader]};
  config.formation.leader = 0;
  config.formation.linear_links.clear();
  config.formation.torsional_links.clear();
  config.shape_offsets_leader_m = {Eigen::Vector2d::Zero()};
  alone.verify = false;
  return alone;
}

SuiteCaseResult run_case(std::uint64_t seed, std::size_t index) {
  const SuiteCase c = draw_suite_case(seed, index);
  SuiteCaseResult r;
  r.index = index;
  r.map_kind = c.map_kind;
  r.map_description = c.map_description;
  r.shape = c.shape;
  r.robots = c.robots;
  r.spacing_m = c.spacing_m;
  r.facing_away = c.facing_away;
  r.people = c.people;
  r.budget_s = c.scenario.duration_s;
  const RunResult run = run_scenario(c.scenario);
  r.outcome = run.outcome;
  r.detail = outcome_detail(run);
  r.time_to_goal_s = run.goal_reached ? run.time_to_goal_s : -1.0;
  r.min_clearance_m = run.min_clearance_m;
  const std::vector<double> reversals = turn_reversals_per_minute(
      run, c.scenario.formation.formation.robot_count(), c.scenario.formation.robot.limits.deadband_angular_radps);
  r.max_turn_reversals_per_min = *std::max_element(reversals.begin(), reversals.end());
  const MotionShare share = motion_share(run);
  r.mean_speed_mps = share.mean_speed_mps;
  r.still_fraction = share.still_fraction;
  const RunResult alone = run_scenario(leader_alone(c.scenario));
  r.leader_alone_time_s = alone.goal_reached ? alone.time_to_goal_s : -1.0;
  if (r.leader_alone_time_s > 0.0) {
    r.efficiency = r.outcome == RunOutcome::kSuccess ? r.leader_alone_time_s / std::max(r.time_to_goal_s, 1e-9) : 0.0;
  }
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::ordered_json counts_json(const SuiteCounts& c) {
  return {{"runs", c.runs},
          {"successes", c.successes},
          {"collisions", c.collisions},
          {"person_contacts", c.person_contacts},
          {"graceful_stops", c.graceful_stops},
          {"timeouts", c.timeouts},
          {"success_rate", c.success_rate},
          {"median_efficiency", c.median_efficiency},
          {"max_turn_reversals_per_min", c.max_turn_reversals_per_min}};
}

template <typename Key>
std::map<Key, std::vector<const SuiteCaseResult*>> group(const SuiteResult& result, Key (*key)(const SuiteCaseResult&)) {
  std::map<Key, std::vector<const SuiteCaseResult*>> groups;
  for (const SuiteCaseResult& r : result.cases) groups[key(r)].push_back(&r);
  return groups;
}

std::string by_shape(const SuiteCaseResult& r) { return to_string(r.shape); }
int by_robots(const SuiteCaseResult& r) { return r.robots; }
std::string by_map(const SuiteCaseResult& r) { return to_string(r.map_kind); }

std::string replay_command(const std::string& dir, std::size_t index) {
  const std::string cases = (std::filesystem::path(dir) / "cases" / std::to_string(index)).string();
  return "formation-harness run " + cases + "/scenario.yaml --out " + cases + "/run";
}

}  // namespace

SuiteCounts count(const std::vector<const SuiteCaseResult*>& cases) {
  SuiteCounts c;
  std::vector<double> efficiencies;
  for (const SuiteCaseResult* r : cases) {
    ++c.runs;
    switch (r->outcome) {
      case RunOutcome::kSuccess: ++c.successes; break;
      case RunOutcome::kCollision:
        ++c.collisions;
        c.person_contacts += r->detail.find("touched a person") != std::string::npos;
        break;
      case RunOutcome::kGracefulStop: ++c.graceful_stops; break;
      case RunOutcome::kTimeout: ++c.timeouts; break;
    }
    if (r->efficiency >= 0.0) efficiencies.push_back(r->efficiency);
    c.max_turn_reversals_per_min = std::max(c.max_turn_reversals_per_min, r->max_turn_reversals_per_min);
  }
  c.success_rate = c.runs ? static_cast<double>(c.successes) / static_cast<double>(c.runs) : 0.0;
  c.median_efficiency = median(efficiencies);
  return c;
}

SuiteResult run_suite(std::uint64_t seed, std::size_t count, unsigned jobs,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  SuiteResult result;
  result.seed = seed;
  result.cases.resize(count);
  run_in_parallel(count, jobs, [&](std::size_t i) { result.cases[i] = run_case(seed, i); }, progress);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void write_suite_outputs(const SuiteResult& result, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  std::vector<const SuiteCaseResult*> all;
  for (const SuiteCaseResult& r : result.cases) all.push_back(&r);
  const SuiteCounts total = count(all);

  nlohmann::ordered_json summary = counts_json(total);
  summary["seed"] = result.seed;
  summary["wall_time_s"] = result.wall_time_s;
  nlohmann::ordered_json shapes = nlohmann::ordered_json::array(), robots = nlohmann::ordered_json::array(),
                         maps = nlohmann::ordered_json::array(), failures = nlohmann::ordered_json::array();
  for (const auto& [shape, cases] : group(result, by_shape)) {
    nlohmann::ordered_json row{{"shape", shape}};
    row.update(counts_json(count(cases)));
    shapes.push_back(row);
  }
  for (const auto& [n, cases] : group(result, by_robots)) {
    nlohmann::ordered_json row{{"robots", n}};
    row.update(counts_json(count(cases)));
    robots.push_back(row);
  }
  for (const auto& [kind, cases] : group(result, by_map)) {
    nlohmann::ordered_json row{{"map", kind}};
    row.update(counts_json(count(cases)));
    maps.push_back(row);
  }
  for (const SuiteCaseResult& r : result.cases) {
    if (r.outcome == RunOutcome::kSuccess) continue;
    failures.push_back({{"case", r.index}, {"outcome", to_string(r.outcome)}, {"detail", r.detail},
                        {"replay", replay_command(dir, r.index)}});
    write_suite_case(draw_suite_case(result.seed, r.index), (fs::path(dir) / "cases" / std::to_string(r.index)).string());
  }
  summary["by_shape"] = shapes;
  summary["by_robot_count"] = robots;
  summary["by_map"] = maps;
  summary["failures"] = failures;
  std::ofstream json(fs::path(dir) / "summary.json");
  json << summary.dump(2) << "\n";
  if (!json) throw std::runtime_error("cannot write " + (fs::path(dir) / "summary.json").string());

  std::ofstream csv(fs::path(dir) / "cases.csv");
  csv << "case,map,map_description,shape,robots,spacing_m,facing_away,people,budget_s,outcome,detail,time_to_goal_s,"
         "leader_alone_time_s,efficiency,min_clearance_m,max_turn_reversals_per_min,mean_speed_mps,still_fraction\n";
  for (const SuiteCaseResult& r : result.cases) {
    // Commas inside a field would split it: written as semicolons.
    const auto field = [](std::string text) {
      std::replace(text.begin(), text.end(), ',', ';');
      return text;
    };
    csv << r.index << "," << to_string(r.map_kind) << "," << field(r.map_description) << "," << to_string(r.shape) << ","
        << r.robots << "," << r.spacing_m << "," << (r.facing_away ? 1 : 0) << "," << r.people << "," << r.budget_s << ","
        << to_string(r.outcome) << "," << field(r.detail) << "," << r.time_to_goal_s << "," << r.leader_alone_time_s << ","
        << r.efficiency << "," << r.min_clearance_m << "," << r.max_turn_reversals_per_min << "," << r.mean_speed_mps
        << "," << r.still_fraction << "\n";
  }
  if (!csv) throw std::runtime_error("cannot write " + (fs::path(dir) / "cases.csv").string());

  std::ofstream md(fs::path(dir) / "summary.md");
  const auto row = [&](const std::string& name, const SuiteCounts& c) {
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %zu | %zu | %zu (%zu people) | %zu | %zu | %.1f %% | %.2f | %.1f |\n",
                  name.c_str(), c.runs, c.successes, c.collisions, c.person_contacts, c.graceful_stops, c.timeouts,
                  100.0 * c.success_rate, c.median_efficiency, c.max_turn_reversals_per_min);
    md << line;
  };
  const char* header =
      "| | runs | successes | collisions | graceful stops | timeouts | success | median efficiency | max turn "
      "reversals / min |\n|---|---|---|---|---|---|---|---|---|\n";
  md << "# Generated suite, seed " << result.seed << "\n\n"
     << result.cases.size() << " cases (maps, formations, starts and goals drawn from the seed; "
     << "`formation-harness suite --cases " << result.cases.size() << " --seed " << result.seed << "`), "
     << "in " << static_cast<long>(result.wall_time_s) << " s. Efficiency: the leader's time alone over the "
     << "formation's, 0 where the formation failed and the leader alone did not.\n\n"
     << "![outcomes by shape and robot count](suite.png)\n\n" << header;
  row("all", total);
  md << "\n" << header;
  for (const auto& [shape, cases] : group(result, by_shape)) row(shape, count(cases));
  md << "\n" << header;
  for (const auto& [n, cases] : group(result, by_robots)) row(std::to_string(n) + " robots", count(cases));
  md << "\n" << header;
  for (const auto& [kind, cases] : group(result, by_map)) row(kind, count(cases));
  md << "\n## Failures\n\n";
  if (failures.empty()) md << "None.\n";
  for (const SuiteCaseResult& r : result.cases) {
    if (r.outcome == RunOutcome::kSuccess) continue;
    md << "- case " << r.index << " (" << r.map_description << "; " << to_string(r.shape) << " of " << r.robots << ", "
       << r.spacing_m << " m): " << to_string(r.outcome) << ", " << r.detail << ". `" << replay_command(dir, r.index)
       << "`\n";
  }
  if (!md) throw std::runtime_error("cannot write " + (fs::path(dir) / "summary.md").string());
}

}  // namespace harness
