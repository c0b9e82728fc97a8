// formation-harness: runs a formation scenario in simulation, verifies it with FCL, and
// writes trajectory.csv and metrics.json (and observations.json when the scenario names the
// paper's observations); sweeps seeds and merges a sweep's shards; reproduces the paper's experiments.
//
// Exit status: 0 goal reached and collision-free (reproduce: every observation holds); 1
// the run failed its verdict (collision, timeout, stuck, a stop by the planner; reproduce:
// an observation not reproduced); 2 bad input.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <thread>
#include <tuple>
#include <sstream>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "harness/observe/observations_output.h"
#include "harness/observe/observe_run.h"
#include "harness/run/diagnostics_output.h"
#include "harness/run/experiment_runner.h"
#include "harness/run/parallel_runs.h"
#include "harness/run/run_outputs.h"
#include "harness/run/sweep.h"
#include "harness/run/sweep_merge.h"
#include "harness/run/verify_recording.h"
#include "harness/scenario/load_scenario.h"
#include "harness/scenario/quick_scenario.h"
#include "harness/suite/suite.h"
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

// Runs one of the report scripts (scripts/make-report, make-sweep-report, make-suite-report:
// Debian's python3 and matplotlib) on `dir`, found beside an installed executable or in the
// source tree it was built from. A missing script or a failing one is reported, and the
// results already written stand.
void draw_with_script(const char* executable, const char* script_name, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::canonical(fs::path(executable), error);
  const std::vector<fs::path> candidates{self.parent_path() / "../share/formation/scripts" / script_name,
                                         fs::path(FORMATION_SOURCE_DIR) / "scripts" / script_name};
  for (const fs::path& script : candidates) {
    if (!fs::exists(script)) continue;
    const auto quoted = [](const std::string& s) {
      std::string q = "'";
      for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    const std::string command = "/usr/bin/python3 " + quoted(script.string()) + " " + quoted(dir) + " > /dev/null";
    if (std::system(command.c_str()) != 0) {
      std::fprintf(stderr, "formation-harness: %s failed on %s; nothing drawn\n", script.string().c_str(), dir.c_str());
    }
    return;
  }
  std::fprintf(stderr, "formation-harness: scripts/%s not found; nothing drawn\n", script_name);
}

// A run's report.md and report.html.
void draw_report(const char* executable, const std::string& run_dir) { draw_with_script(executable, "make-report", run_dir); }

// Fault levels given on the command line, replacing the scenario's (negative or empty: keep).
struct FaultFlags {
  double laser_noise_m = -1.0, scan_drop = -1.0, spurious = -1.0, drift = -1.0, radio_latency_ms = -1.0, radio_loss = -1.0;
  double cycle_delay_ms = -1.0, cycle_jitter_ms = -1.0, missed_cycles = -1.0, bunched_scans = -1.0;
  std::string blackout, motor_failure, disappear;
};

void add_fault_options(CLI::App* command, FaultFlags* f) {
  const auto probability = CLI::Range(0.0, 1.0);
  command->add_option("--laser-noise", f->laser_noise_m, "fault: laser range noise sigma [m]")->check(CLI::NonNegativeNumber);
  command->add_option("--scan-drop", f->scan_drop, "fault: probability a scan is lost")->check(probability);
  command->add_option("--spurious", f->spurious, "fault: probability a reading is a spurious short one")->check(probability);
  command->add_option("--drift", f->drift, "fault: localisation drift [m per sqrt(s)]")->check(CLI::NonNegativeNumber);
  command->add_option("--radio-latency-ms", f->radio_latency_ms, "fault: radio latency [ms]")->check(CLI::NonNegativeNumber);
  command->add_option("--radio-loss", f->radio_loss, "fault: probability a radio message is lost")->check(probability);
  command->add_option("--cycle-delay-ms", f->cycle_delay_ms, "fault: a command takes effect this late [ms]")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--cycle-jitter-ms", f->cycle_jitter_ms, "fault: and up to this much later, uniformly [ms]")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--missed-cycles", f->missed_cycles, "fault: probability a robot's control cycle does not run")
      ->check(probability);
  command->add_option("--bunched-scans", f->bunched_scans, "fault: probability a scan arrives late, with the next")
      ->check(probability);
  command->add_option("--blackout", f->blackout, "fault: ROBOT,FROM_S,DURATION_S: one robot's radio is silent for a while");
  command->add_option("--motor-failure", f->motor_failure, "fault: ROBOT,AT_S: a robot stops dead");
  command->add_option("--disappear", f->disappear, "fault: ROBOT,AT_S: a robot stops dead and its radio goes silent for good");
}

// "ROBOT,NUMBER[,NUMBER]" with ROBOT a robot of the formation.
std::pair<std::string, std::vector<double>> robot_and_numbers(const std::string& text, std::size_t numbers,
                                                              const std::string& option, const harness::Scenario& s) {
  const std::size_t comma = text.find(',');
  const std::string robot = text.substr(0, comma);
  const auto& names = s.formation.formation.robot_names;
  if (std::find(names.begin(), names.end(), robot) == names.end()) {
    throw formation::ConfigError("<command line>", option, "'" + robot + "' is not a robot of the formation");
  }
  if (comma == std::string::npos) throw formation::ConfigError("<command line>", option, "expected ROBOT,... got '" + text + "'");
  return {robot, parse_numbers(text.substr(comma + 1), numbers, option)};
}

void apply_fault_flags(const FaultFlags& f, harness::Scenario* s) {
  if (f.laser_noise_m >= 0.0) s->laser.range_noise_sigma_m = f.laser_noise_m;
  if (f.scan_drop >= 0.0) s->faults.scan_drop_probability = f.scan_drop;
  if (f.spurious >= 0.0) s->faults.spurious_reading_probability = f.spurious;
  if (f.drift >= 0.0) s->faults.localisation_drift_m_per_sqrt_s = f.drift;
  if (f.radio_latency_ms >= 0.0) s->radio.latency_s = f.radio_latency_ms / 1000.0;
  if (f.radio_loss >= 0.0) s->radio.loss_probability = f.radio_loss;
  if (f.cycle_delay_ms >= 0.0) s->faults.timing.delay_s = f.cycle_delay_ms / 1000.0;
  if (f.cycle_jitter_ms >= 0.0) s->faults.timing.jitter_s = f.cycle_jitter_ms / 1000.0;
  if (f.missed_cycles >= 0.0) s->faults.timing.missed_cycle_probability = f.missed_cycles;
  if (f.bunched_scans >= 0.0) s->faults.timing.bunched_scan_probability = f.bunched_scans;
  if (!f.blackout.empty()) {
    const auto [robot, v] = robot_and_numbers(f.blackout, 2, "--blackout", *s);
    if (v[0] < 0.0 || v[1] <= 0.0) throw formation::ConfigError("<command line>", "--blackout", "needs FROM_S >= 0 and DURATION_S > 0");
    s->faults.radio_blackout = harness::RadioBlackout{robot, v[0], v[1]};
  }
  for (const auto& [text, kind, option] :
       {std::tuple{f.motor_failure, harness::RobotFailure::Kind::kMotorFailure, "--motor-failure"},
        std::tuple{f.disappear, harness::RobotFailure::Kind::kDisappears, "--disappear"}}) {
    if (text.empty()) continue;
    const auto [robot, v] = robot_and_numbers(text, 1, option, *s);
    if (v[0] < 0.0) throw formation::ConfigError("<command line>", option, "needs AT_S >= 0");
    s->faults.robot_failure = harness::RobotFailure{kind, robot, v[0]};
  }
}

// The fault flags as given, to replay a run.
std::string fault_flags_text(const FaultFlags& f) {
  std::ostringstream out;
  const auto number = [&](const char* flag, double value) {
    if (value >= 0.0) out << " " << flag << " " << value;
  };
  number("--laser-noise", f.laser_noise_m);
  number("--scan-drop", f.scan_drop);
  number("--spurious", f.spurious);
  number("--drift", f.drift);
  number("--radio-latency-ms", f.radio_latency_ms);
  number("--radio-loss", f.radio_loss);
  number("--cycle-delay-ms", f.cycle_delay_ms);
  number("--cycle-jitter-ms", f.cycle_jitter_ms);
  number("--missed-cycles", f.missed_cycles);
  number("--bunched-scans", f.bunched_scans);
  if (!f.blackout.empty()) out << " --blackout " << f.blackout;
  if (!f.motor_failure.empty()) out << " --motor-failure " << f.motor_failure;
  if (!f.disappear.empty()) out << " --disappear " << f.disappear;
  return out.str();
}

// Creates `out` unless it already holds one of `result_files` and `force` is off; says why
// on standard error when it cannot. `what` names the results in the message.
bool prepare_output_dir(const std::filesystem::path& out, const std::vector<std::string>& result_files, bool force,
                        const char* what) {
  for (const std::string& file : result_files) {
    if (!force && std::filesystem::exists(out / file)) {
      std::cerr << "formation-harness: " << out.string() << " already holds " << what << "; pass --force to overwrite\n";
      return false;
    }
  }
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) {
    std::cerr << "formation-harness: cannot create " << out.string() << ": " << error.message() << "\n";
    return false;
  }
  return true;
}

// Writes a run's files into `out`: trajectory.csv, metrics.json, diagnostics.jsonl when the
// run recorded them, observations.json when the scenario names observations (returned),
// environment.bt on request. Throws std::runtime_error when a file cannot be written.
std::vector<harness::Observation> write_run_outputs(const harness::Scenario& scenario, const harness::RunResult& result,
                                                    const std::filesystem::path& out, bool write_octomap) {
  harness::write_trajectory_csv(result, scenario.formation.formation.robot_names, (out / "trajectory.csv").string());
  harness::write_metrics_json(result, (out / "metrics.json").string());
  if (scenario.record_diagnostics) harness::write_diagnostics_jsonl(scenario, result, (out / "diagnostics.jsonl").string());
  if (write_octomap) harness::write_environment_octree(scenario.world_map, 2.0, (out / "environment.bt").string());
  std::vector<harness::Observation> observations = harness::observe_run(scenario, result);
  if (scenario.observations) harness::write_observations_json(observations, (out / "observations.json").string());
  return observations;
}

// Runs each failed seed of a sweep once more with diagnostics on and keeps its files and
// report in out/failures/SEED/, naming the folder in its SweepRun. The run is the sweep's
// own (recording never changes a trajectory): a different outcome is a fault, and throws.
void keep_failed_runs(const char* executable, const harness::Scenario& base, const std::filesystem::path& out,
                      unsigned jobs, harness::SweepResult* result) {
  std::vector<harness::SweepRun*> failed;
  for (harness::SweepRun& r : result->runs) {
    if (r.outcome != harness::RunOutcome::kSuccess) failed.push_back(&r);
  }
  std::vector<std::string> errors(failed.size());
  harness::run_in_parallel(
      failed.size(), jobs,
      [&](std::size_t i) {
        harness::SweepRun& r = *failed[i];
        harness::Scenario variant = base;
        variant.seed = r.seed;
        variant.record_diagnostics = true;
        const harness::RunResult again = harness::run_scenario(variant);
        if (again.outcome != r.outcome || again.sim_time_s != r.sim_time_s) {
          errors[i] = "seed " + std::to_string(r.seed) + " ended otherwise when run again";
          return;
        }
        const std::string folder = "failures/" + std::to_string(r.seed);
        try {
          std::filesystem::create_directories(out / folder);
          write_run_outputs(variant, again, out / folder, false);
        } catch (const std::exception& e) {
          errors[i] = e.what();
          return;
        }
        draw_report(executable, (out / folder).string());
        r.replay_dir = folder;
      },
      nullptr);
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error(e);
  }
}

void print_run_line(const harness::Scenario& scenario, const harness::RunResult& result) {
  std::printf("%s: %s, %s, %.1f s simulated in %.2f s (%.0f x real time)\n", scenario.name.c_str(),
              result.goal_reached ? "goal reached" : formation::to_string(result.leader_status),
              !result.verified ? "not verified" : result.collision_free ? "collision-free" : result.collision_description.c_str(),
              result.sim_time_s, result.wall_time_s, result.real_time_factor);
  if (result.leader_blockage) std::printf("planner: %s\n", formation::describe(*result.leader_blockage).c_str());
  if (std::isfinite(result.min_clearance_m)) {
    std::printf("min clearance %.3f m (%s at t = %.1f s), formation error rms %.3f m, final %.3f m\n",
                result.min_clearance_m, result.min_clearance_robot.c_str(), result.min_clearance_time_s,
                result.formation_error_rms_m, result.formation_error_final_m);
  }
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
  run->add_option("--formation", shape_name, "quick mode: triangle, line, wedge, column or diamond")
      ->check(CLI::IsMember({"triangle", "line", "wedge", "column", "diamond"}))
      ->capture_default_str();
  run->add_option("--robots", robot_count, "quick mode: number of robots")->check(CLI::Range(2, 100))->capture_default_str();
  run->add_option("--spacing", spacing_m, "quick mode: spacing between robots [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  double duration_s = -1.0;
  run->add_option("--duration", duration_s,
                  "simulated time, replacing the scenario's [s]; the default in quick mode, and for a scenario "
                  "file without duration_s: twice the leader's first E* path at 0.3 m/s, at least 60 s")
      ->check(CLI::PositiveNumber);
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
  bool exhaustive = false;
  run->add_flag("--exhaustive", exhaustive,
                "verify with every FCL query at every step, none skipped on a bound (slow; confirms a verdict)");
  bool no_report = false;
  run->add_flag("--no-report", no_report, "do not draw report.md and report.html (scripts/make-report)");
  bool no_diagnostics = false;
  run->add_flag("--no-diagnostics", no_diagnostics,
                "do not record diagnostics.jsonl (the report then replays poses, links and plans only)");
  bool write_octomap = false;
  run->add_flag("--octomap", write_octomap, "also write the environment as an OctoMap (environment.bt, for octovis)");
  FaultFlags run_faults;
  add_fault_options(run, &run_faults);

  CLI::App* sweep = app.add_subcommand(
      "sweep", "run many seeds of a scenario in parallel, with faults, and summarise the outcomes");
  std::string sweep_scenario, sweep_out;
  std::size_t sweep_seeds = 0;
  std::uint64_t first_seed = 1;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool sweep_force = false;
  sweep->add_option("scenario", sweep_scenario, "scenario file (YAML)")->required();
  sweep->add_option("--seeds", sweep_seeds, "number of seeded runs")->required()->check(CLI::Range(1, 1000000));
  sweep->add_option("--first-seed", first_seed, "seed of the first run; the others follow")->capture_default_str();
  sweep->add_option("--jobs", jobs, "parallel runs (default: the number of cores)")->check(CLI::Range(1, 256));
  sweep->add_option("--out", sweep_out, "directory for summary.json, summary.md, runs.csv and plots")->required();
  sweep->add_flag("--force", sweep_force, "overwrite a summary already in --out");
  bool keep_failures = false;
  sweep->add_flag("--keep-failures", keep_failures,
                  "run every seed that failed once more, recording diagnostics, and keep its files and report in "
                  "failures/SEED/ (linked from summary.html)");
  bool sweep_check_only = false;
  sweep->add_flag("--check-only", sweep_check_only, "check the scenario and the options, and run nothing");
  FaultFlags sweep_faults;
  add_fault_options(sweep, &sweep_faults);

  CLI::App* merge = app.add_subcommand(
      "merge", "combine shards of one sweep (sweeps of consecutive seeds) into the summary one sweep would write");
  std::vector<std::string> merge_shards;
  std::string merge_out;
  bool merge_force = false;
  merge->add_option("shards", merge_shards, "directories written by 'sweep'")->required();
  merge->add_option("--out", merge_out, "directory for the merged summary.json, summary.md, runs.csv and plots")->required();
  merge->add_flag("--force", merge_force, "overwrite a summary already in --out");

  CLI::App* suite = app.add_subcommand(
      "suite", "run a generated suite of maps, formations, starts and goals, and summarise the outcomes");
  std::size_t suite_cases = 0;
  std::uint64_t suite_seed = 1;
  std::string suite_out;
  bool suite_force = false;
  suite->add_option("--cases", suite_cases, "number of cases")->required()->check(CLI::Range(1, 100000));
  suite->add_option("--seed", suite_seed, "the suite's seed: it draws every case")->capture_default_str();
  suite->add_option("--jobs", jobs, "parallel cases (default: the number of cores)")->check(CLI::Range(1, 256));
  suite->add_option("--out", suite_out, "directory for summary.json, summary.md, cases.csv and failed cases")->required();
  suite->add_flag("--force", suite_force, "overwrite a summary already in --out");

  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "run the paper's experiments, check their observations and write summary.md and summary.json");
  std::vector<std::string> reproduce_scenarios;
  std::string reproduce_out;
  bool reproduce_force = false, reproduce_no_report = false;
  reproduce->add_option("scenarios", reproduce_scenarios, "scenario files with an observations block")->required();
  reproduce->add_option("--out", reproduce_out, "directory for one folder per experiment and the summary")->required();
  reproduce->add_flag("--force", reproduce_force, "overwrite results already in --out");
  reproduce->add_flag("--no-report", reproduce_no_report, "do not draw each run's report.md and report.html");

  CLI::App* verify = app.add_subcommand(
      "verify", "re-check a recorded run (trajectory.csv) against its scenario's map, independently of the run");
  std::string run_dir;
  verify->add_option("dir", run_dir, "a directory written by 'run'")->required();
  bool verify_exhaustive = false;
  verify->add_flag("--exhaustive", verify_exhaustive,
                   "make the run again from its scenario and seed with every FCL query at every step, and compare "
                   "its verdict and minima with the recorded ones (slow)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // Help is not an error; every malformed or out-of-range option is bad input (exit 2).
    return app.exit(error) == 0 ? 0 : 2;
  }

  if (verify->parsed() && verify_exhaustive) {
    namespace fs = std::filesystem;
    try {
      const harness::RecordedRun recorded = harness::read_metrics_json((fs::path(run_dir) / "metrics.json").string());
      harness::Scenario scenario = harness::load_scenario(recorded.scenario_file);
      scenario.seed = recorded.seed;
      scenario.verify_exhaustively = true;
      const harness::RunResult again = harness::run_scenario(scenario);
      // Only the same run can confirm a verdict: its recording must be the recorded one.
      const fs::path remade = fs::temp_directory_path() / ("formation-verify-" + std::to_string(::getpid()) + ".csv");
      harness::write_trajectory_csv(again, scenario.formation.formation.robot_names, remade.string());
      const auto file_text = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
      };
      const bool same_run = file_text(remade) == file_text(fs::path(run_dir) / "trajectory.csv");
      fs::remove(remade);
      if (!same_run) {
        std::cerr << "formation-harness: " << run_dir << ": the scenario and seed give another trajectory than the "
                  << "recorded one (made with command-line options, or the files changed): nothing to compare\n";
        return 2;
      }
      const bool agree = again.collision_free == recorded.collision_free &&
                         again.collision_description == recorded.collision &&
                         again.min_clearance_m == recorded.min_clearance_m &&
                         again.min_inter_robot_distance_m == recorded.min_inter_robot_distance_m;
      std::printf("%s: made again with exhaustive verification: the same trajectory; %s; %s, min clearance %.6f m, "
                  "min distance between robots %.6f m\n",
                  run_dir.c_str(), agree ? "verdict and minima agree with the recorded ones" : "verdict or minima DIFFER",
                  again.collision_free ? "collision-free" : again.collision_description.c_str(), again.min_clearance_m,
                  again.min_inter_robot_distance_m);
      return agree && again.collision_free ? 0 : 1;
    } catch (const formation::ConfigError& error) {
      std::cerr << "formation-harness: " << error.what() << "\n";
      return 2;
    } catch (const std::exception& error) {
      std::cerr << "formation-harness: " << error.what() << "\n";
      return 2;
    }
  }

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

  if (reproduce->parsed()) {
    namespace fs = std::filesystem;
    std::vector<harness::Scenario> scenarios;
    try {
      for (const std::string& path : reproduce_scenarios) {
        scenarios.push_back(harness::load_scenario(path));
        scenarios.back().record_diagnostics = true;
        if (!scenarios.back().observations) {
          throw formation::ConfigError(path, "observations", "missing: reproduce checks a scenario's observations");
        }
        for (std::size_t k = 0; k + 1 < scenarios.size(); ++k) {
          if (scenarios[k].name == scenarios.back().name) {
            throw formation::ConfigError(path, "name", "'" + scenarios.back().name + "' is also " + scenarios[k].source +
                                                           "'s: each run's folder is named after its scenario");
          }
        }
      }
    } catch (const formation::ConfigError& error) {
      std::cerr << "formation-harness: " << error.what() << "\n";
      return 2;
    }
    const fs::path out(reproduce_out);
    if (!prepare_output_dir(out, {"summary.json"}, reproduce_force, "a summary")) return 2;
    std::vector<harness::RunResult> results;
    results.reserve(scenarios.size());
    std::vector<harness::ExperimentReport> reports;
    try {
      for (std::size_t k = 0; k < scenarios.size(); ++k) {
        const harness::Scenario& scenario = scenarios[k];
        std::printf("[%zu/%zu] %s (%s)\n", k + 1, scenarios.size(), scenario.name.c_str(), scenario.source.c_str());
        std::fflush(stdout);
        const fs::path run_dir = out / scenario.name;
        if (!prepare_output_dir(run_dir, {"metrics.json"}, reproduce_force, "results")) return 2;
        results.push_back(harness::run_scenario(scenario, ::isatty(STDERR_FILENO) != 0 ? show_progress : nullptr));
        harness::ExperimentReport report{scenario.source, scenario.name, &results.back(),
                                         write_run_outputs(scenario, results.back(), run_dir, false)};
        if (!reproduce_no_report) draw_report(argv[0], run_dir.string());
        print_run_line(scenario, results.back());
        std::fputs(harness::observations_text(report.observations).c_str(), stdout);
        std::fflush(stdout);
        reports.push_back(std::move(report));
      }
      harness::write_reproduction_summary(reports, out.string());
    } catch (const std::exception& e) {
      std::cerr << "formation-harness: " << e.what() << "\n";
      return 2;
    }
    std::size_t holding = 0;
    for (const harness::ExperimentReport& r : reports) holding += harness::all_hold(r.observations) ? 1 : 0;
    std::printf("%zu of %zu experiments show every observation; summary: %s\n", holding, reports.size(),
                (out / "summary.md").string().c_str());
    return holding == reports.size() ? 0 : 1;
  }

  if (suite->parsed()) {
    namespace fs = std::filesystem;
    const fs::path out(suite_out);
    if (!prepare_output_dir(out, {"summary.json"}, suite_force, "a summary")) return 2;
    const bool terminal = ::isatty(STDERR_FILENO) != 0;
    const harness::SuiteResult result = harness::run_suite(
        suite_seed, suite_cases, jobs,
        terminal ? std::function<void(std::size_t, std::size_t)>(
                       [](std::size_t done, std::size_t count) { show_progress(static_cast<double>(done) / count); })
                 : nullptr);
    try {
      harness::write_suite_outputs(result, out.string());
    } catch (const std::exception& e) {
      std::cerr << "formation-harness: " << e.what() << "\n";
      return 2;
    }
    draw_with_script(argv[0], "make-suite-report", out.string());
    std::vector<const harness::SuiteCaseResult*> all;
    for (const harness::SuiteCaseResult& r : result.cases) all.push_back(&r);
    const harness::SuiteCounts c = harness::count(all);
    std::printf("suite %llu: %zu cases: %zu successes, %zu graceful stops, %zu timeouts, %zu collisions (%zu with "
                "people; %.1f %% success), median efficiency %.2f, at most %.1f turn reversals per minute, in %.1f s\n",
                static_cast<unsigned long long>(suite_seed), c.runs, c.successes, c.graceful_stops, c.timeouts,
                c.collisions, c.person_contacts, 100.0 * c.success_rate, c.median_efficiency,
                c.max_turn_reversals_per_min, result.wall_time_s);
    return c.collisions == 0 ? 0 : 1;
  }

  if (merge->parsed()) {
    harness::SweepOutput merged;
    try {
      std::vector<harness::SweepOutput> shards;
      for (const std::string& dir : merge_shards) shards.push_back(harness::read_sweep_output(dir));
      merged = harness::merge_sweep_outputs(shards);
    } catch (const formation::ConfigError& error) {
      std::cerr << "formation-harness: " << error.what() << "\n";
      return 2;
    }
    const std::filesystem::path out(merge_out);
    if (!prepare_output_dir(out, {"summary.json"}, merge_force, "a summary")) return 2;
    try {
      harness::write_sweep_summary(merged.result, merged.header, out.string());
    } catch (const std::exception& e) {
      std::cerr << "formation-harness: " << e.what() << "\n";
      return 2;
    }
    draw_with_script(argv[0], "make-sweep-report", out.string());
    const harness::SweepResult& result = merged.result;
    std::printf("%s: %zu shards, %zu runs (seeds %llu-%llu): %zu successes, %zu graceful stops, %zu timeouts, "
                "%zu collisions (%.1f %% success)\n",
                merged.header.scenario_name.c_str(), merged.header.shards.size(), result.runs.size(),
                static_cast<unsigned long long>(result.runs.front().seed),
                static_cast<unsigned long long>(result.runs.back().seed), result.successes, result.graceful_stops,
                result.timeouts, result.collisions, 100.0 * result.success_rate());
    return result.collisions == 0 ? 0 : 1;
  }

  if (sweep->parsed()) {
    namespace fs = std::filesystem;
    harness::Scenario base;
    try {
      base = harness::load_scenario(sweep_scenario);
      apply_fault_flags(sweep_faults, &base);
    } catch (const formation::ConfigError& error) {
      std::cerr << "formation-harness: " << error.what() << "\n";
      return 2;
    }
    if (sweep_check_only) {
      std::printf("%s: %zu seeds from %llu would run\n", base.name.c_str(), sweep_seeds,
                  static_cast<unsigned long long>(first_seed));
      return 0;
    }
    const fs::path out(sweep_out);
    if (!prepare_output_dir(out, {"summary.json"}, sweep_force, "a summary")) return 2;
    const bool terminal = ::isatty(STDERR_FILENO) != 0;
    harness::SweepResult result = harness::run_sweep(
        base, first_seed, sweep_seeds, jobs,
        terminal ? std::function<void(std::size_t, std::size_t)>(
                       [](std::size_t done, std::size_t count) { show_progress(static_cast<double>(done) / count); })
                 : nullptr);
    const std::string replay = "formation-harness run " + base.source + " --seed SEED --out DIR" + fault_flags_text(sweep_faults);
    // A failure to keep a failed run is reported, and the sweep's summary is written all the same.
    bool kept_all = true;
    if (keep_failures) {
      try {
        keep_failed_runs(argv[0], base, out, jobs, &result);
      } catch (const std::exception& e) {
        std::cerr << "formation-harness: keeping the failed runs: " << e.what() << "\n";
        kept_all = false;
      }
    }
    try {
      harness::write_sweep_summary(result, harness::sweep_header(base, jobs, replay), out.string());
    } catch (const std::exception& e) {
      std::cerr << "formation-harness: " << e.what() << "\n";
      return 2;
    }
    draw_with_script(argv[0], "make-sweep-report", out.string());
    std::printf("%s: %zu runs: %zu successes, %zu graceful stops, %zu timeouts, %zu collisions (%.1f %% success) in %.1f s\n",
                base.name.c_str(), result.runs.size(), result.successes, result.graceful_stops, result.timeouts,
                result.collisions, 100.0 * result.success_rate(), result.wall_time_s);
    if (!kept_all) return 2;
    return result.collisions == 0 ? 0 : 1;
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
                                                              {"column", harness::QuickShape::kColumn},
                                                              {"diamond", harness::QuickShape::kDiamond}};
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
  try {
    apply_fault_flags(run_faults, &scenario);
  } catch (const formation::ConfigError& error) {
    std::cerr << "formation-harness: " << error.what() << "\n";
    return 2;
  }
  if (seed >= 0) scenario.seed = static_cast<std::uint64_t>(seed);
  if (duration_s > 0.0) scenario.duration_s = duration_s;
  if (!map_path.empty()) std::printf("%s: a budget of %.0f s\n", scenario.name.c_str(), scenario.duration_s);
  if (physics_step_ms > 0.0) scenario.physics_step_s = physics_step_ms / 1000.0;
  if (control_period_ms > 0.0) scenario.control_period_s = control_period_ms / 1000.0;
  if (scenario.control_period_s < scenario.physics_step_s - 1e-12) {
    std::cerr << "formation-harness: the control period (" << 1000.0 * scenario.control_period_s
              << " ms) must not be shorter than the physics step (" << 1000.0 * scenario.physics_step_s << " ms)\n";
    return 2;
  }
  if (no_verify) scenario.verify = false;
  scenario.verify_exhaustively = exhaustive;
  scenario.record_diagnostics = !no_diagnostics;

  namespace fs = std::filesystem;
  const fs::path out(out_dir);
  if (!prepare_output_dir(out, {"metrics.json", "trajectory.csv"}, force, "results")) return 2;

  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const harness::RunResult result = harness::run_scenario(scenario, terminal ? show_progress : nullptr);
  std::vector<harness::Observation> observations;
  try {
    observations = write_run_outputs(scenario, result, out, write_octomap);
  } catch (const std::exception& e) {
    std::cerr << "formation-harness: " << e.what() << "\n";
    return 2;
  }
  if (!no_report) draw_report(argv[0], out.string());
  print_run_line(scenario, result);
  std::fputs(harness::observations_text(observations).c_str(), stdout);
  // Unverified runs (--no-verify) are judged on the goal alone.
  return result.goal_reached && (result.collision_free || !result.verified) ? 0 : 1;
}
