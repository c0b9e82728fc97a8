// The robots' motion: smooth turning, the followers' still start, and commanded against
// actual velocities.
#include <algorithm>
#include <cmath>

#include "harness/run/motion_figures.h"
#include "observation_checks.h"

namespace harness {
namespace {

// A robot is still at a record when its controller sent (0, 0) and it is not moving.
constexpr double kStillSpeed_mps = 0.005;

bool is_still(const TrajectorySample& s) {
  return s.commanded.linear_mps == 0.0 && s.commanded.angular_radps == 0.0 &&
         std::abs(s.actual.linear_mps) < kStillSpeed_mps && std::abs(s.actual.angular_radps) < kStillSpeed_mps;
}

void add_turn_reversals(const CheckInput& in, double bound_per_min, std::vector<Observation>* out) {
  const std::vector<double> rates =
      turn_reversals_per_minute(in.result, in.timeline.robots(), in.scenario.formation.robot.limits.deadband_angular_radps);
  const double minutes = in.result.sim_time_s / 60.0;
  double worst_rate = 0.0;
  std::size_t worst_robot = 0, total = 0;
  for (formation::RobotIndex k = 0; k < rates.size(); ++k) {
    total += static_cast<std::size_t>(std::lround(rates[k] * minutes));
    if (rates[k] > worst_rate) {
      worst_rate = rates[k];
      worst_robot = k;
    }
  }
  out->push_back({"smooth_motion",
                  "each robot reverses its turning direction at most " + format_number(bound_per_min, 1) +
                      " times per minute (turn rates outside the dead band)",
                  worst_rate <= bound_per_min,
                  {{"max_turn_reversals_per_min", worst_rate, "1/min"},
                   {"worst_robot_index", static_cast<double>(worst_robot), ""},
                   {"turn_reversals_all_robots", static_cast<double>(total), ""}}});
}

void add_still_start(const CheckInput& in, std::size_t min_cycles, std::vector<Observation>* out) {
  std::size_t fewest = in.timeline.records();
  bool forces_grew = true;
  double start_force = 0.0, departure_force = 0.0;
  for (formation::RobotIndex k = 0; k < in.timeline.robots(); ++k) {
    if (k == in.scenario.formation.formation.leader) continue;
    std::size_t still = 0;
    while (still < in.timeline.records() && is_still(in.timeline.at(still, k))) ++still;
    fewest = std::min(fewest, still);
    if (still == 0) {
      forces_grew = false;
      continue;
    }
    const double first = in.timeline.at(0, k).force_N, last = in.timeline.at(still - 1, k).force_N;
    forces_grew = forces_grew && last > first;
    start_force = std::max(start_force, first);
    departure_force = std::max(departure_force, last);
  }
  out->push_back({"still_at_start",
                  "at the start every follower stays still for more than " + std::to_string(min_cycles) +
                      " control cycles while its spring force grows (the dead band holds it)",
                  fewest > min_cycles && forces_grew,
                  {{"fewest_still_cycles", static_cast<double>(fewest), "cycles"},
                   {"largest_force_at_start", start_force, "N"},
                   {"largest_force_when_moving_off", departure_force, "N"}}});
}

void add_velocity_tracking(const CheckInput& in, double bound_fraction, std::vector<Observation>* out) {
  // The command sent at one record against the velocity the robot has at the next: what
  // it reached under that command during one control period.
  const formation::MotionLimits& limits = in.scenario.formation.robot.limits;
  const std::size_t cycles = in.result.cycles.size();
  double worst_v = 0.0, worst_w = 0.0;
  for (formation::RobotIndex k = 0; k < in.timeline.robots(); ++k) {
    double sum_v = 0.0, sum_w = 0.0;
    for (std::size_t c = 1; c < cycles; ++c) {
      const TrajectorySample& sent = in.timeline.at(c - 1, k);
      const TrajectorySample& reached = in.timeline.at(c, k);
      sum_v += std::pow(sent.commanded.linear_mps - reached.actual.linear_mps, 2);
      sum_w += std::pow(sent.commanded.angular_radps - reached.actual.angular_radps, 2);
    }
    const double n = cycles > 1 ? static_cast<double>(cycles - 1) : 1.0;
    worst_v = std::max(worst_v, std::sqrt(sum_v / n));
    worst_w = std::max(worst_w, std::sqrt(sum_w / n));
  }
  const double fraction = std::max(worst_v / limits.max_forward_mps, worst_w / limits.max_angular_radps);
  out->push_back({"velocity_tracking",
                  "commanded and actual velocities stay close: RMS difference at most " +
                      format_number(100.0 * bound_fraction, 0) + " % of the speed and turn-rate limits",
                  fraction <= bound_fraction,
                  {{"rms_linear_difference", worst_v, "m/s"},
                   {"rms_angular_difference", worst_w, "rad/s"},
                   {"largest_fraction_of_limit", 100.0 * fraction, "%"}}});
}

}  // namespace

void add_motion_checks(const CheckInput& in, std::vector<Observation>* out) {
  if (in.spec.max_turn_reversals_per_min) add_turn_reversals(in, *in.spec.max_turn_reversals_per_min, out);
  if (in.spec.min_still_cycles_at_start) add_still_start(in, *in.spec.min_still_cycles_at_start, out);
  if (in.spec.max_velocity_tracking_fraction) add_velocity_tracking(in, *in.spec.max_velocity_tracking_fraction, out);
}

}  // namespace harness
