#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/run/run_result.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// One run of a sweep, as the summary keeps it.
struct SweepRun {
  std::uint64_t seed = 0;
  RunOutcome outcome = RunOutcome::kTimeout;
  std::string detail;  ///< the collision, or the leader's status for a stop or timeout
  double min_clearance_m = 0.0;
  double time_to_goal_s = -1.0;  ///< -1 when not reached
  double sim_time_s = 0.0;
  /// Where the sweep kept this run's files and report (sweep --keep-failures): relative to
  /// the sweep's directory, or a shard's path once merged; empty when not kept.
  std::string replay_dir;
};

/// A sweep's runs, in seed order, and their counts.
struct SweepResult {
  std::vector<SweepRun> runs;
  std::size_t successes = 0, graceful_stops = 0, timeouts = 0, collisions = 0;
  double wall_time_s = 0.0;
  double success_rate() const { return runs.empty() ? 0.0 : static_cast<double>(successes) / runs.size(); }
};

/// Sets the four outcome counts from `result->runs`.
void count_outcomes(SweepResult* result);

/// What a sweep's summary says about how its runs were made. Two sweeps whose headers
/// agree in everything but `jobs` give the same outcome per seed, so their runs can be
/// merged (harness/run/sweep_merge.h).
struct SweepHeader {
  std::string scenario_name;
  std::string scenario_file;         ///< absolute
  std::string inputs_fingerprint;    ///< content of every input file (sweep_identity.h)
  std::string build_fingerprint;     ///< content of the harness executable that ran it
  std::string faults_json;           ///< the fault levels, as summary.json's "faults"
  std::string replay_command;        ///< reruns one seed, "SEED" where the seed goes
  unsigned jobs = 1;                 ///< parallel runs, summed over merged shards
  std::vector<std::string> shards;   ///< the shard directories merged, empty for one sweep
};

/// The header of a sweep of `scenario` on `jobs` threads with the given replay command.
/// Throws std::runtime_error when an input file or the executable cannot be read.
SweepHeader sweep_header(const Scenario& scenario, unsigned jobs, const std::string& replay_command);

/// Runs `scenario` with seeds first_seed, first_seed + 1, ... (`count` of them) on `jobs`
/// threads (>= 1). Each run is independent of the others and of the thread it ran on, so
/// a seed's outcome is what `formation-harness run --seed` gives. `progress(done, count)`
/// (may be empty) is called from the workers, serialised, after each run.
SweepResult run_sweep(const Scenario& scenario, std::uint64_t first_seed, std::size_t count, unsigned jobs,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Writes summary.json, summary.md and runs.csv (one row per seed) into `dir`. Throws
/// std::runtime_error when a file cannot be written.
void write_sweep_summary(const SweepResult& result, const SweepHeader& header, const std::string& dir);

}  // namespace harness
