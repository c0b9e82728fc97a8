// The zone where only one robot fits: one at a time, the second follower's slow-down and
// its way to the leader, and where the angular perturbations are.
#include <algorithm>
#include <cmath>
#include <optional>

#include "observation_checks.h"

namespace harness {
namespace {

// A robot "slows down" when its speed falls below this fraction of its mean speed over
// the same number of cycles before the first follower entered.
constexpr double kSlowFraction = 0.9;

double mean_speed(const TeamTimeline& t, formation::RobotIndex k, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t c = from; c < to; ++c) sum += t.at(c, k).actual.linear_mps;
  return to > from ? sum / static_cast<double>(to - from) : 0.0;
}

std::optional<std::size_t> first_below(const TeamTimeline& t, formation::RobotIndex k, std::size_t from, std::size_t to,
                                       double speed_mps) {
  for (std::size_t c = from; c < to; ++c) {
    if (t.at(c, k).actual.linear_mps < speed_mps) return c;
  }
  return std::nullopt;
}

}  // namespace

void add_single_file_checks(const CheckInput& in, std::vector<Observation>* out) {
  if (!in.spec.single_file_zone) return;
  const Zone& zone = *in.spec.single_file_zone;
  const TeamTimeline& t = in.timeline;
  const std::size_t records = std::min(t.records(), in.result.cycles.size());
  const formation::RobotIndex leader = in.scenario.formation.formation.leader;

  // One at a time: never two footprints wholly inside together.
  std::size_t most_inside = 0;
  std::vector<std::optional<std::size_t>> entered(t.robots()), left(t.robots());
  for (std::size_t c = 0; c < records; ++c) {
    std::size_t inside = 0;
    for (formation::RobotIndex k = 0; k < t.robots(); ++k) {
      if (t.wholly_in(zone, c, k, in.scenario.formation.robot.footprint.length_m, in.scenario.formation.robot.footprint.width_m)) ++inside;
      if (t.centre_in(zone, c, k)) {
        if (!entered[k]) entered[k] = c;
        left[k] = c;
      }
    }
    most_inside = std::max(most_inside, inside);
  }
  const std::size_t passed =
      static_cast<std::size_t>(std::count_if(entered.begin(), entered.end(), [](const auto& e) { return e.has_value(); }));
  out->push_back({"one_at_a_time:" + zone.name,
                  "every robot passes " + zone.name + ", and never are two footprints wholly inside it together",
                  passed == t.robots() && most_inside <= 1,
                  {{"robots_that_passed", static_cast<double>(passed), ""},
                   {"most_footprints_inside_together", static_cast<double>(most_inside), ""}}});

  // The followers in the order they entered.
  std::vector<formation::RobotIndex> followers;
  for (formation::RobotIndex k = 0; k < t.robots(); ++k) {
    if (k != leader && entered[k]) followers.push_back(k);
  }
  std::sort(followers.begin(), followers.end(), [&](auto a, auto b) { return *entered[a] < *entered[b]; });
  bool slows = false, propagates = false;
  double ratio = 0.0, lag_cycles = -1.0;
  if (followers.size() >= 2) {
    const formation::RobotIndex first = followers[0], second = followers[1];
    const std::size_t a0 = *entered[first], a1 = *left[first] + 1;
    const std::size_t before = a0 >= a1 - a0 ? a0 - (a1 - a0) : 0;
    const double second_before = mean_speed(t, second, before, a0);
    ratio = second_before > 0.0 ? mean_speed(t, second, a0, a1) / second_before : 0.0;
    slows = second_before > 0.0 && ratio < kSlowFraction;
    const std::optional<std::size_t> second_onset = first_below(t, second, a0, a1, kSlowFraction * second_before);
    const double leader_before = mean_speed(t, leader, before, a0);
    const std::optional<std::size_t> leader_onset =
        second_onset ? first_below(t, leader, *second_onset, std::min(records, a1 + (a1 - a0)),
                                   kSlowFraction * leader_before)
                     : std::nullopt;
    if (second_onset && leader_onset) {
      propagates = true;
      lag_cycles = static_cast<double>(*leader_onset - *second_onset);
    }
  }
  out->push_back({"second_follower_slows",
                  "the follower entering second slows below " + format_number(100.0 * kSlowFraction, 0) +
                      " % of its speed while the first is inside",
                  slows,
                  {{"mean_speed_inside_over_before", ratio, ""}}});
  out->push_back({"slow_down_reaches_leader",
                  "after the second follower slows, the leader slows too (lag in control cycles)",
                  propagates,
                  {{"lag", lag_cycles, "cycles"}}});

  // Angular perturbations: the change of each robot's turn rate between records, as an
  // angular acceleration, RMS while a robot's centre is in the zone against the rest.
  double sum_in = 0.0, sum_out = 0.0;
  std::size_t n_in = 0, n_out = 0;
  for (std::size_t c = 1; c < records; ++c) {
    bool any_in = false;
    for (formation::RobotIndex k = 0; k < t.robots(); ++k) any_in = any_in || t.centre_in(zone, c, k);
    const double dt = t.time_s(c) - t.time_s(c - 1);
    for (formation::RobotIndex k = 0; k < t.robots(); ++k) {
      const double a = (t.at(c, k).actual.angular_radps - t.at(c - 1, k).actual.angular_radps) / dt;
      (any_in ? sum_in : sum_out) += a * a;
      ++(any_in ? n_in : n_out);
    }
  }
  const double rms_in = n_in ? std::sqrt(sum_in / static_cast<double>(n_in)) : 0.0;
  const double rms_out = n_out ? std::sqrt(sum_out / static_cast<double>(n_out)) : 0.0;
  out->push_back({"perturbations_in:" + zone.name,
                  "angular perturbations concentrate while robots are in " + zone.name +
                      ": RMS angular acceleration there above the rest of the run's",
                  n_in > 0 && rms_in > rms_out,
                  {{"rms_angular_acceleration_inside", rms_in, "rad/s^2"},
                   {"rms_angular_acceleration_elsewhere", rms_out, "rad/s^2"}}});
}

}  // namespace harness
