// The formation's shape: deformed inside the narrow places, taken back after the last one.
#include <algorithm>
#include <optional>

#include "observation_checks.h"

namespace harness {
namespace {

bool any_centre_in(const CheckInput& in, const Zone& zone, std::size_t record) {
  for (formation::RobotIndex k = 0; k < in.timeline.robots(); ++k) {
    if (in.timeline.centre_in(zone, record, k)) return true;
  }
  return false;
}

}  // namespace

void add_shape_checks(const CheckInput& in, std::vector<Observation>* out) {
  const std::vector<CycleSample>& cycles = in.result.cycles;
  const std::string tolerance =
      format_number(100.0 * in.spec.shape_tolerance_fraction, 0) + " % of the rest spacing (" +
      format_number(in.shape_tolerance_m, 3) + " m)";
  for (const Zone& zone : in.spec.narrow_zones) {
    std::size_t inside = 0;
    double max_error = 0.0, sum_error = 0.0;
    for (std::size_t c = 0; c < cycles.size(); ++c) {
      if (!any_centre_in(in, zone, c)) continue;
      ++inside;
      max_error = std::max(max_error, cycles[c].formation_error_m);
      sum_error += cycles[c].formation_error_m;
    }
    out->push_back({"deformed_in:" + zone.name,
                    "inside " + zone.name + " the formation is deformed: its largest formation error exceeds " + tolerance,
                    inside > 0 && max_error > in.shape_tolerance_m,
                    {{"cycles_inside", static_cast<double>(inside), "cycles"},
                     {"max_formation_error", max_error, "m"},
                     {"max_formation_error_of_rest_spacing", 100.0 * max_error / in.rest_spacing_m, "%"},
                     {"mean_formation_error", inside > 0 ? sum_error / static_cast<double>(inside) : 0.0, "m"}}});
  }

  std::vector<Zone> places = in.spec.narrow_zones;
  if (in.spec.single_file_zone) places.push_back(*in.spec.single_file_zone);
  if (places.empty()) return;
  // The last cycle with a robot in any of the places; the shape is judged after it.
  std::optional<std::size_t> last_inside;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    for (const Zone& zone : places) {
      if (any_centre_in(in, zone, c)) last_inside = c;
    }
  }
  // The first cycle after it from which the error stays below the tolerance to the end.
  std::optional<std::size_t> recovered;
  if (last_inside) {
    for (std::size_t c = cycles.size(); c > *last_inside + 1; --c) {
      if (cycles[c - 1].formation_error_m >= in.shape_tolerance_m) break;
      recovered = c - 1;
    }
  }
  const double exit_time = last_inside ? cycles[*last_inside].time_s : -1.0;
  out->push_back({"recovers_shape",
                  "after the last narrow place the formation error returns below " + tolerance +
                      " and stays there to the end of the run",
                  recovered.has_value(),
                  {{"left_last_place_at", exit_time, "s"},
                   {"recovery_time_after_leaving", recovered ? cycles[*recovered].time_s - exit_time : -1.0, "s"},
                   {"final_formation_error", cycles.empty() ? 0.0 : cycles.back().formation_error_m, "m"},
                   {"final_formation_error_of_rest_spacing",
                    cycles.empty() ? 0.0 : 100.0 * cycles.back().formation_error_m / in.rest_spacing_m, "%"}}});
}

}  // namespace harness
