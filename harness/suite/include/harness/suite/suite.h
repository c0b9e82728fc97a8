#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/run/run_result.h"
#include "harness/suite/suite_case.h"

namespace harness {

/// One case's outcome, as the suite's summary keeps it.
struct SuiteCaseResult {
  std::size_t index = 0;
  MapKind map_kind = MapKind::kCave;
  std::string map_description;
  QuickShape shape = QuickShape::kTriangle;
  int robots = 0;
  double spacing_m = 0.0;
  bool facing_away = false;
  int people = 0;
  double budget_s = 0.0;
  RunOutcome outcome = RunOutcome::kTimeout;
  std::string detail;  ///< the collision, or the leader's status
  double time_to_goal_s = -1.0;  ///< -1 when not reached
  /// The leader alone on the same case: its time to the goal, -1 when it did not reach it.
  double leader_alone_time_s = -1.0;
  /// leader_alone_time_s / time_to_goal_s; 0 when the formation failed where the leader
  /// alone got through; -1 (no figure) when the leader alone failed too.
  double efficiency = -1.0;
  double min_clearance_m = 0.0;
  /// The most turn reversals a robot made per minute (turn_reversals_per_minute).
  double max_turn_reversals_per_min = 0.0;
  /// Mean speed over robots and the run [m/s], and the fraction of cycles a robot stood.
  double mean_speed_mps = 0.0;
  double still_fraction = 0.0;
};

/// Counts of a group of cases (the whole suite, one shape, one robot count).
struct SuiteCounts {
  std::size_t runs = 0, successes = 0, collisions = 0, graceful_stops = 0, timeouts = 0;
  /// Of the collisions, those in which the contact was with a person (scripted people walk
  /// their paths whatever is in the way).
  std::size_t person_contacts = 0;
  double success_rate = 0.0;
  /// Median of the cases' efficiencies that have one (-1 when none has).
  double median_efficiency = -1.0;
  double max_turn_reversals_per_min = 0.0;
};

struct SuiteResult {
  std::uint64_t seed = 0;
  std::vector<SuiteCaseResult> cases;  ///< by index
  double wall_time_s = 0.0;
};

/// Counts over `cases`.
SuiteCounts count(const std::vector<const SuiteCaseResult*>& cases);

/// Runs cases 0 .. count - 1 of the suite of `seed` on `jobs` threads (>= 1), each with FCL
/// verification and once more with its leader alone (unverified) for the efficiency.
/// Deterministic: a case's result does not depend on the thread or the other cases.
/// `progress(done, count)` (may be empty) is called serialised after each case.
SuiteResult run_suite(std::uint64_t seed, std::size_t count, unsigned jobs,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Writes summary.json (runs, successes, collisions, person_contacts, graceful_stops,
/// timeouts, success_rate, median_efficiency, and rows by shape, by robot count and by map kind),
/// summary.md, cases.csv, and for every failed case its files under cases/INDEX/
/// (write_suite_case) with its replay command. Throws std::runtime_error when a file
/// cannot be written.
void write_suite_outputs(const SuiteResult& result, const std::string& dir);

}  // namespace harness
