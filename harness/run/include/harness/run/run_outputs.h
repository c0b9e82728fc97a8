#pragma once

#include <cstdint>
#include <string>

#include "harness/run/run_result.h"

namespace harness {

/// trajectory.csv's header line and its number of columns.
constexpr const char* kTrajectoryCsvHeader =
    "time_s,robot,x_m,y_m,theta_rad,cmd_v_mps,cmd_w_radps,v_mps,w_radps,clearance_m,force_N,in_deadband";
constexpr std::size_t kTrajectoryCsvColumns = 12;

/// Writes trajectory.csv: one row per robot and control cycle (and, for a run stopped by a
/// contact, a last row per robot at the physics step where it stopped), the columns of
/// kTrajectoryCsvHeader (TrajectorySample's fields; the clearance is the one at the last
/// physics step, inf before the first; in_deadband is 0 or 1), fixed formatting, so two
/// runs of the same scenario and seed give identical files. Throws std::runtime_error when
/// the file cannot be written.
void write_trajectory_csv(const RunResult& result, const std::vector<std::string>& robot_names,
                          const std::string& path);

/// Writes metrics.json: the verdict and every figure of RunResult, keys in a fixed order.
void write_metrics_json(const RunResult& result, const std::string& path);

/// What a metrics.json written by write_metrics_json says of its run: the scenario file
/// and the recorded verdict. Throws formation::ConfigError naming the file and key when it
/// is missing or malformed.
struct RecordedRun {
  std::string scenario_file;
  std::uint64_t seed = 1;
  bool collision_free = false;
  std::string collision;  ///< the first contact, empty when none
  /// Closest approaches [m]; +infinity where metrics.json has null (none measured).
  double min_clearance_m = 0.0;
  double min_inter_robot_distance_m = 0.0;
};
RecordedRun read_metrics_json(const std::string& path);

}  // namespace harness
