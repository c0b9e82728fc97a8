#include "harness/observe/observe_run.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "observation_checks.h"

namespace harness {

std::string format_number(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::vector<Observation> observe_run(const Scenario& scenario, const RunResult& result) {
  std::vector<Observation> out;
  if (!scenario.observations) return out;
  double rest_spacing_m = std::numeric_limits<double>::infinity();
  for (const formation::LinearLink& link : scenario.formation.formation.linear_links) {
    rest_spacing_m = std::min(rest_spacing_m, link.rest_distance_m);
  }
  const ObservationSpec& spec = *scenario.observations;
  const CheckInput in{scenario,
                      spec,
                      result,
                      TeamTimeline(result, scenario.formation.formation.robot_count()),
                      rest_spacing_m,
                      spec.shape_tolerance_fraction * rest_spacing_m};
  add_run_checks(in, &out);
  add_shape_checks(in, &out);
  add_motion_checks(in, &out);
  add_single_file_checks(in, &out);
  add_replan_check(in, &out);
  return out;
}

bool all_hold(const std::vector<Observation>& observations) {
  return !observations.empty() &&
         std::all_of(observations.begin(), observations.end(), [](const Observation& o) { return o.holds; });
}

}  // namespace harness
