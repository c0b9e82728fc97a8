// formation-harness: runs a formation scenario in simulation, verifies it with FCL, and
// writes trajectory.csv and metrics.json.
//
// Exit status: 0 goal reached and collision-free; 1 the run failed its verdict
// (collision, timeout, stuck, a stop by the planner); 2 bad input.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "harness/run/experiment_runner.h"
#include "harness/run/run_outputs.h"
#include "harness/run/verify_recording.h"
#include "harness/scenario/load_scenario.h"
#include "harness/scenario/quick_scenario.h"
#include "harness/verify/octomap_export.h"

namespace {

// Parses "a,b,c" into exactly `count` numbers; throws ConfigError naming the option.
std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string field; std::getline(in, field, ',');) {
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !std::isfinite(value)) {
      throw formation::ConfigError("<command line>", option, "expected a number, got '" + field + "'");
    }
    values.push_back(value);
  }
  if (values.size() != count) {
    throw formation::ConfigError("<command line>", option,
                                 "expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  }
  return values;
}

// Draws report.md and report.html with scripts/make-report (Debian's python3 and
// matplotlib), found beside an installed executable or in the source tree it was built
// from. A missing script or interpreter is reported, and the run's verdict stands.
void draw_report(const char* executable, const std::string& run_dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::canonical(fs::path(executable), error);
  const std::vector<fs::path> candidates{self.parent_path() / "../share/formation/scripts/make-report",
                                         fs::path(FORMATION_SOURCE_DIR) / "scripts/make-report"};
  for (const fs::path& script : candidates) {
    if (!fs::exists(script)) continue;
    const auto quoted = [](const std::string& s) {
      std::string q = "'";
      for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    const std::string command = "/usr/bin/python3 " + quoted(script.string()) + " " + quoted(run_dir) + " > /dev/null";
    if (std::system(command.c_str()) != 0) {
      std::fprintf(stderr, "formation-harness: the report was not drawn (%s failed)\n", script.string().c_str());
    }
    return;
  }
  std::fprintf(stderr, "formation-harness: scripts/make-report not found; no report drawn\n");
}

// A progress bar on a terminal; nothing when standard error is not one.
void show_progress(double fraction) {
  static int last = -1;
  const int percent = static_cast<int>(100.0 * fraction);
  if (percent == last) return;
  last = percent;
  const int filled = percent / 5;
  std::fprintf(stderr, "\r[%-20.*s] %3d%%", filled, "####################", percent);
  if (percent >= 100) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run formation scenarios in simulation and verify that they are collision-free."};
  app.require_subcommand(1);
  CLI::App* run = app.add_subcommand("run", "run a scenario and write trajectory.csv and metrics.json");
  std::string scenario_path, out_dir, map_path, start_text, goal_text, shape_name = "triangle";
  std::int64_t seed = -1;
  int robot_count = 3;
  double spacing_m = 1.5;
  bool force = false;
  run->add_option("scenario", scenario_path, "scenario file (YAML); or give --map, --start and --goal");
  CLI::Option* map_option = run->add_option("--map", map_path, "quick mode: a map_server YAML map");
  run->add_option("--start", start_text, "quick mode: the leader's start X,Y,THETA_DEG [m, m, deg]")->needs(map_option);
  run->add_option("--goal", goal_text, "quick mode: the goal X,Y [m]")->needs(map_option);
  run->add_option("--formation", shape_name, "quick mode: triangle, line, wedge or column")
      ->check(CLI::IsMember({"triangle", "line", "wedge", "column"}))
      ->capture_default_str();
  run->add_option("--robots", robot_count, "quick mode: number of robots")->check(CLI::Range(2, 100))->capture_default_str();
  run->add_option("--spacing", spacing_m, "quick mode: spacing between robots [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run->add_option("--out", out_dir, "directory for the results")->required();
  run->add_option("--seed", seed, "seed, replacing the scenario's")->check(CLI::NonNegativeNumber);
  run->add_flag("--force", force, "overwrite results already in --out");
  double physics_step_ms = -1.0, control_period_ms = -1.0;
  bool no_verify = false;
  run->add_option("--physics-step-ms", physics_step_ms, "physics step, replacing the scenario's [ms]")
      ->check(CLI::PositiveNumber);
  run->add_option("--control-period-ms", control_period_ms, "control period, replacing the scenario's [ms]")
      ->check(CLI::PositiveNumber);
  run->add_flag("--no-verify", no_verify, "skip the FCL verification (for speed comparisons)");
  bool no_report = false;
  run->add_flag("--no-report", no_report, "do not draw report.md and report.html (scripts/make-report)");
  bool write_octomap = false;
  run->add_flag("--octomap", write_octomap, "also write the environment as an OctoMap (environment.bt, for octovis)");
  CLI::App* verify = app.add_subcommand(
      "verify", "re-check a recorded run (trajectory.csv) against its scenario's map, independently of the run");
  std::string run_dir;
  verify->add_option("dir", run_dir, "a directory written by 'run'")->required();
  CLI11_PARSE(app, argc, argv);

  if (verify->parsed()) {
    namespace fs = std::filesystem;
    try {
      const harness::RecordedRun recorded = harness::read_metrics_json((fs::path(run_dir) / "metrics.json").string());
      const harness::Scenario scenario = harness::load_scenario(recorded.scenario_file);
      const harness::RecordingVerdict verdict =
          harness::verify_recording(scenario, (fs::path(run_dir) / "trajectory.csv").string());
      std::printf("%s: %zu recorded poses re-checked: %s; min clearance %.3f m, min distance between robots %.3f m\n",
                  run_dir.c_str(), verdict.samples,
                  verdict.collision_free ? "collision-free" : verdict.first_contact.c_str(), verdict.min_clearance_m,
                  verdict.min_inter_robot_distance_m);
      if (verdict.collision_free != recorded.collision_free) {
        std::printf("note: the run itself recorded collision_free = %s (it checks every physics step, and people)\n",
                    recorded.collision_free ? "true" : "false");
      }
      return verdict.collision_free ? 0 : 1;
    } catch (const formation::ConfigError& error) {
      std::cerr << "formation-harness: " << error.what() << "\n";
      return 2;
    }
  }

  harness::Scenario scenario;
  try {
    if (!map_path.empty()) {
      if (!scenario_path.empty()) throw formation::ConfigError("<command line>", "scenario", "give a scenario file or --map, not both");
      const std::vector<double> start = parse_numbers(start_text, 3, "--start");
      const std::vector<double> goal = parse_numbers(goal_text, 2, "--goal");
      const std::map<std::string, harness::QuickShape> shapes{{"triangle", harness::QuickShape::kTriangle},
                                                              {"line", harness::QuickShape::kLine},
                                                              {"wedge", harness::QuickShape::kWedge},
                                                              {"column", harness::QuickShape::kColumn}};
      scenario = harness::quick_scenario(map_path, {start[0], start[1], start[2]}, {goal[0], goal[1]},
                                         shapes.at(shape_name), robot_count, spacing_m);
    } else if (!scenario_path.empty()) {
      scenario = harness::load_scenario(scenario_path);
    } else {
      throw formation::ConfigError("<command line>", "scenario", "give a scenario file, or --map with --start and --goal");
    }
  } catch (const formation::ConfigError& error) {
    std::cerr << "formation-harness: " << error.what() << "\n";
    return 2;
  }
  if (seed >= 0) scenario.seed = static_cast<std::uint64_t>(seed);
  if (physics_step_ms > 0.0) scenario.physics_step_s = physics_step_ms / 1000.0;
  if (control_period_ms > 0.0) scenario.control_period_s = control_period_ms / 1000.0;
  if (scenario.control_period_s < scenario.physics_step_s - 1e-12) {
    std::cerr << "formation-harness: the control period (" << 1000.0 * scenario.control_period_s
              << " ms) must not be shorter than the physics step (" << 1000.0 * scenario.physics_step_s << " ms)\n";
    return 2;
  }
  if (no_verify) scenario.verify = false;

  namespace fs = std::filesystem;
  const fs::path out(out_dir);
  if (!force && (fs::exists(out / "metrics.json") || fs::exists(out / "trajectory.csv"))) {
    std::cerr << "formation-harness: " << out.string() << " already holds results; pass --force to overwrite\n";
    return 2;
  }
  std::error_code error;
  fs::create_directories(out, error);
  if (error) {
    std::cerr << "formation-harness: cannot create " << out.string() << ": " << error.message() << "\n";
    return 2;
  }

  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const harness::RunResult result = harness::run_scenario(scenario, terminal ? show_progress : nullptr);
  try {
    harness::write_trajectory_csv(result, scenario.formation.formation.robot_names, (out / "trajectory.csv").string());
    harness::write_metrics_json(result, (out / "metrics.json").string());
    if (write_octomap) harness::write_environment_octree(scenario.world_map, 2.0, (out / "environment.bt").string());
  } catch (const std::exception& e) {
    std::cerr << "formation-harness: " << e.what() << "\n";
    return 2;
  }
  if (!no_report) draw_report(argv[0], out.string());
  std::printf("%s: %s, %s, %.1f s simulated in %.2f s (%.0f x real time)\n", scenario.name.c_str(),
              result.goal_reached ? "goal reached" : formation::to_string(result.leader_status),
              !result.verified ? "not verified" : result.collision_free ? "collision-free" : result.collision_description.c_str(),
              result.sim_time_s,
              result.wall_time_s, result.real_time_factor);
  if (std::isfinite(result.min_clearance_m)) {
    std::printf("min clearance %.3f m (%s at t = %.1f s), formation error rms %.3f m, final %.3f m\n",
                result.min_clearance_m, result.min_clearance_robot.c_str(), result.min_clearance_time_s,
                result.formation_error_rms_m, result.formation_error_final_m);
  }
  // Unverified runs (--no-verify) are judged on the goal alone.
  return result.goal_reached && (result.collision_free || !result.verified) ? 0 : 1;
}
