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
};

/// A sweep's runs, in seed order, and their counts.
struct SweepResult {
  std::vector<SweepRun> runs;
  std::size_t successes = 0, graceful_stops = 0, timeouts = 0, collisions = 0;
  double wall_time_s = 0.0;
  double success_rate() const { return runs.empty() ? 0.0 : static_cast<double>(successes) / runs.size(); }
};

/// Runs `scenario` with seeds first_seed, first_seed + 1, ... (`count` of them) on `jobs`
/// threads (>= 1). Each run is independent of the others and of the thread it ran on, so
/// a seed's outcome is what `formation-harness run --seed` gives. `progress(done, count)`
/// (may be empty) is called from the workers, serialised, after each run.
SweepResult run_sweep(const Scenario& scenario, std::uint64_t first_seed, std::size_t count, unsigned jobs,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Writes summary.json, summary.md and runs.csv (one row per seed) into `dir`.
/// `replay_command` is the command that reruns one seed with the same faults, with
/// "SEED" where the seed goes. Throws std::runtime_error when a file cannot be written.
void write_sweep_summary(const SweepResult& result, const Scenario& scenario, unsigned jobs,
                         const std::string& replay_command, const std::string& dir);

}  // namespace harness
