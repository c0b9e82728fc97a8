#pragma once

#include <string>

#include "harness/run/run_result.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// diagnostics.jsonl's format version (the header record's "format").
constexpr int kDiagnosticsFormat = 1;

/// Writes diagnostics.jsonl: what the report's replay draws beyond trajectory.csv. One JSON
/// object per line, in time order (at one time: plans, people, then robots):
///  - "header": robot names, the leader, the footprint, the linear links with their rest
///    distances, the goal, the control period and the people's radius;
///  - "plan": the leader's global path each time it was (re)planned (RunResult::plans);
///  - "people": where the walking people were (when the scenario has any);
///  - "cycle": one robot at one control cycle it ran (RunResult::robot_cycles).
/// Lengths in metres to the millimetre, forces in newtons to the milli-newton, fixed
/// formatting, so the same scenario and seed give the same file. harness/README.md
/// documents every key. Throws std::runtime_error when the file cannot be written.
void write_diagnostics_jsonl(const Scenario& scenario, const RunResult& result, const std::string& path);

}  // namespace harness
