#pragma once

#include <vector>

#include "harness/observe/observation.h"
#include "harness/run/run_result.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// Checks on a finished run the observations its scenario asks for (Scenario::observations;
/// none when it asks for none), in a fixed order: the always-on ones (collision-free,
/// goal reached, the largest compute time of a control cycle against the budget, the
/// minimum clearance), then each asked-for one. Definitions: docs/paper-reproduction.md.
std::vector<Observation> observe_run(const Scenario& scenario, const RunResult& result);

/// True when every observation holds (and there is at least one).
bool all_hold(const std::vector<Observation>& observations);

}  // namespace harness
