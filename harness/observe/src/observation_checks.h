#pragma once

#include <vector>

#include "harness/observe/observation.h"
#include "harness/observe/team_timeline.h"
#include "harness/run/run_result.h"
#include "harness/scenario/scenario.h"

namespace harness {

/// What every check reads: the scenario, its observation spec, the run and its timeline.
struct CheckInput {
  const Scenario& scenario;
  const ObservationSpec& spec;
  const RunResult& result;
  TeamTimeline timeline;
  /// The smallest rest distance of the formation's linear links [m], and the formation
  /// error below which the formation is in its shape (spec fraction of it) [m].
  double rest_spacing_m;
  double shape_tolerance_m;
};

// Each appends its observations, in a fixed order (observe_run.cpp calls them in turn).
void add_run_checks(const CheckInput& in, std::vector<Observation>* out);
void add_shape_checks(const CheckInput& in, std::vector<Observation>* out);
void add_motion_checks(const CheckInput& in, std::vector<Observation>* out);
void add_single_file_checks(const CheckInput& in, std::vector<Observation>* out);
void add_replan_check(const CheckInput& in, std::vector<Observation>* out);

/// "12.3" with `digits` decimals, for claims.
std::string format_number(double value, int digits);

}  // namespace harness
