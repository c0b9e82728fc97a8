#pragma once

#include <functional>
#include <string>

#include "harness/run/run_result.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// Runs a scenario: fixed physics steps of the simulated robots, and every control period
/// one cycle of the stack's controller on each robot (its noisy pose, its simulated
/// laser, the teammates' states its radio delivered). With verification on, every
/// physics step measures each footprint's clearance with FCL, checks the motion since the
/// previous step continuously wherever the clearance does not already prove it clear, and
/// does the same between robots and against people. The run stops at the goal, at the
/// first collision, at a stop the leader's planner asks for, or at the scenario's
/// duration.
///
/// `progress(fraction)` (may be empty) is called about a hundred times per run.
RunResult run_scenario(const Scenario& scenario, const std::function<void(double)>& progress = {});

/// The outcome a result's verdict and figures give (RunOutcome's rules).
RunOutcome classify(const RunResult& result);
/// "success", "graceful_stop", "timeout", "collision".
const char* to_string(RunOutcome outcome);
/// A run's outcome in a phrase, for summaries: the first contact of a collision, else the
/// leader's status, with the planner's blockage when it gave up.
std::string outcome_detail(const RunResult& result);

}  // namespace harness
