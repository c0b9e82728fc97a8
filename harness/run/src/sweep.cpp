#include "harness/run/sweep.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/run/experiment_runner.h"
#include "harness/run/parallel_runs.h"
#include "harness/run/sweep_identity.h"

namespace harness {

void count_outcomes(SweepResult* result) {
  result->successes = result->graceful_stops = result->timeouts = result->collisions = 0;
  for (const SweepRun& r : result->runs) {
    switch (r.outcome) {
      case RunOutcome::kSuccess: ++result->successes; break;
      case RunOutcome::kGracefulStop: ++result->graceful_stops; break;
      case RunOutcome::kTimeout: ++result->timeouts; break;
      case RunOutcome::kCollision: ++result->collisions; break;
    }
  }
}

SweepResult run_sweep(const Scenario& scenario, std::uint64_t first_seed, std::size_t count, unsigned jobs,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  SweepResult result;
  result.runs.resize(count);
  run_in_parallel(
      count, jobs,
      [&](std::size_t i) {
        Scenario variant = scenario;
        variant.seed = first_seed + i;
        const RunResult run = run_scenario(variant);
        SweepRun& r = result.runs[i];
        r.seed = variant.seed;
        r.outcome = run.outcome;
        r.detail = outcome_detail(run);
        r.min_clearance_m = run.min_clearance_m;
        r.time_to_goal_s = run.goal_reached ? run.time_to_goal_s : -1.0;
        r.sim_time_s = run.sim_time_s;
      },
      progress);
  count_outcomes(&result);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

nlohmann::ordered_json fault_levels(const Scenario& s) {
  nlohmann::ordered_json f;
  f["laser_noise_sigma_m"] = s.laser.range_noise_sigma_m;
  f["scan_drop"] = s.faults.scan_drop_probability;
  f["spurious_readings"] = s.faults.spurious_reading_probability;
  f["localisation_position_sigma_m"] = s.localisation.position_sigma_m;
  f["drift_m_per_sqrt_s"] = s.faults.localisation_drift_m_per_sqrt_s;
  f["odometry"] = s.odometry.enabled ? nlohmann::ordered_json{{"linear_scale_sigma", s.odometry.linear_scale_sigma},
                                                              {"angular_scale_sigma", s.odometry.angular_scale_sigma}}
                                     : nlohmann::ordered_json(nullptr);
  f["radio_latency_ms"] = 1000.0 * s.radio.latency_s;
  f["radio_loss"] = s.radio.loss_probability;
  if (s.faults.radio_blackout) {
    const RadioBlackout& b = *s.faults.radio_blackout;
    f["radio_blackout"] = {{"robot", b.robot}, {"from_s", b.from_s}, {"duration_s", b.duration_s}};
  } else {
    f["radio_blackout"] = nullptr;
  }
  const TimingFaults& t = s.faults.timing;
  f["timing"] = {{"delay_ms", 1000.0 * t.delay_s},
                 {"jitter_ms", 1000.0 * t.jitter_s},
                 {"missed_cycles", t.missed_cycle_probability},
                 {"bunched_scans", t.bunched_scan_probability}};
  if (s.faults.robot_failure) {
    const RobotFailure& r = *s.faults.robot_failure;
    f["robot_failure"] = {{"robot", r.robot},
                          {"kind", r.kind == RobotFailure::Kind::kMotorFailure ? "motor_failure" : "disappears"},
                          {"at_s", r.at_s}};
  } else {
    f["robot_failure"] = nullptr;
  }
  return f;
}

void open_or_throw(std::ofstream& out, const std::string& path) {
  out.open(path);
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

}  // namespace

SweepHeader sweep_header(const Scenario& scenario, unsigned jobs, const std::string& replay_command) {
  SweepHeader h;
  h.scenario_name = scenario.name;
  h.scenario_file = scenario.source;
  h.inputs_fingerprint = files_fingerprint(scenario.input_files);
  h.build_fingerprint = running_executable_fingerprint();
  h.faults_json = fault_levels(scenario).dump();
  h.replay_command = replay_command;
  h.jobs = jobs;
  return h;
}

void write_sweep_summary(const SweepResult& result, const SweepHeader& header, const std::string& dir) {
  nlohmann::ordered_json j;
  j["scenario"] = header.scenario_name;
  j["scenario_file"] = header.scenario_file;
  j["inputs_fingerprint"] = header.inputs_fingerprint;
  j["build_fingerprint"] = header.build_fingerprint;
  j["runs"] = result.runs.size();
  j["successes"] = result.successes;
  j["graceful_stops"] = result.graceful_stops;
  j["timeouts"] = result.timeouts;
  j["collisions"] = result.collisions;
  j["success_rate"] = result.success_rate();
  j["first_seed"] = result.runs.empty() ? 0 : result.runs.front().seed;
  j["last_seed"] = result.runs.empty() ? 0 : result.runs.back().seed;
  j["faults"] = nlohmann::ordered_json::parse(header.faults_json);
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  for (const SweepRun& r : result.runs) {
    if (r.outcome == RunOutcome::kSuccess) continue;
    nlohmann::ordered_json f{{"seed", r.seed}, {"outcome", to_string(r.outcome)}, {"detail", r.detail}};
    if (!r.replay_dir.empty()) f["replay_dir"] = r.replay_dir;
    failed.push_back(f);
  }
  j["failed_runs"] = failed;
  j["replay"] = header.replay_command;
  j["jobs"] = header.jobs;
  j["wall_time_s"] = result.wall_time_s;
  if (!header.shards.empty()) j["shards"] = header.shards;
  std::ofstream json;
  open_or_throw(json, dir + "/summary.json");
  json << j.dump(2) << "\n";

  std::ofstream csv;
  open_or_throw(csv, dir + "/runs.csv");
  csv << "seed,outcome,min_clearance_m,time_to_goal_s,sim_time_s\n";
  char line[256];
  for (const SweepRun& r : result.runs) {
    std::snprintf(line, sizeof line, "%llu,%s,%.17g,%.17g,%.17g\n", static_cast<unsigned long long>(r.seed),
                  to_string(r.outcome), r.min_clearance_m, r.time_to_goal_s, r.sim_time_s);
    csv << line;
  }

  std::ofstream md;
  open_or_throw(md, dir + "/summary.md");
  md << "# Sweep of " << header.scenario_name << "\n\n";
  md << result.runs.size() << " seeds from " << j["first_seed"].get<std::uint64_t>() << ", " << header.jobs << " jobs, "
     << result.wall_time_s << " s";
  if (!header.shards.empty()) md << " in all, merged from " << header.shards.size() << " shards";
  md << ".\n\n";
  md << "| outcome | runs |\n|---|---|\n";
  md << "| success | " << result.successes << " |\n| graceful stop | " << result.graceful_stops << " |\n";
  md << "| timeout | " << result.timeouts << " |\n| collision | " << result.collisions << " |\n\n";
  std::snprintf(line, sizeof line, "Success rate: %.1f %%.\n\n", 100.0 * result.success_rate());
  md << line;
  md << "Fault levels: `" << j["faults"].dump() << "`\n\n";
  if (!failed.empty()) {
    md << "| seed | outcome | detail | kept |\n|---|---|---|---|\n";
    for (const auto& f : failed) {
      md << "| " << f["seed"].get<std::uint64_t>() << " | " << f["outcome"].get<std::string>() << " | "
         << f["detail"].get<std::string>() << " | ";
      if (f.contains("replay_dir")) md << "[report](" << f["replay_dir"].get<std::string>() << "/report.html)";
      md << " |\n";
    }
    md << "\nReplay one, with the same faults: `" << header.replay_command << "`\n\n";
  }
  md << "![outcomes](outcomes.png)\n![minimum clearance](min_clearance.png)\n![time to goal](time_to_goal.png)\n";
}

}  // namespace harness
