#pragma once

#include <string>
#include <vector>

#include "harness/observe/observation.h"
#include "harness/run/run_result.h"

namespace harness {

/// Writes observations.json: `all_hold` and, per observation, `id`, `claim`, `holds` and
/// its figures ({name: {value, unit}}). Throws std::runtime_error when it cannot write.
void write_observations_json(const std::vector<Observation>& observations, const std::string& path);

/// The observations as lines for a terminal: "[holds] id: figure value unit, ...".
std::string observations_text(const std::vector<Observation>& observations);

/// One experiment of a reproduction: the run's folder, its result and what it showed.
struct ExperimentReport {
  std::string scenario_file;
  std::string run_dir;  ///< relative to the summary's folder
  const RunResult* result = nullptr;
  std::vector<Observation> observations;
};

/// Writes summary.json and summary.md in `out_dir`: a row per experiment with
/// collision-free, goal reached, time, minimum clearance, the largest control-cycle
/// compute time, and its observations with their figures; `all_hold` when every
/// observation of every experiment holds. Throws std::runtime_error when it cannot write.
void write_reproduction_summary(const std::vector<ExperimentReport>& experiments, const std::string& out_dir);

}  // namespace harness
