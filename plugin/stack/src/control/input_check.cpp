#include "formation/control/input_check.h"

#include <algorithm>
#include <cmath>

namespace formation {

bool state_is_fresh(const std::optional<RobotState>& state, double now_s, const InputCheckOptions& options) {
  return state && state->is_finite() && std::abs(now_s - state->stamp_s) <= options.teammate_timeout_s;
}

bool scan_is_fresh(const LaserScan& scan, double now_s, const InputCheckOptions& options) {
  return std::isfinite(scan.stamp_s) && std::abs(now_s - scan.stamp_s) <= options.scan_timeout_s;
}

const LaserScan* leader_scan_if_fresh(const LaserScan* scan, double now_s, const InputCheckOptions& options) {
  return scan != nullptr && scan_is_fresh(*scan, now_s, options) ? scan : nullptr;
}

InputCheck::InputCheck(const FormationSpec& spec, RobotIndex self, const InputCheckOptions& options)
    : spec_(spec),
      self_(self),
      options_(options),
      linked_(spec.robot_count(), false),
      fresh_(spec.robot_count(), false),
      endpoints_(spec.robot_count()) {
  bool has_torsional_link = false;
  for (const TorsionalLink& link : spec.torsional_links) has_torsional_link |= link.a == self || link.b == self;
  torsion_needs_leader_ = spec.angle_reference == AngleReference::kLeaderHeading && self != spec.leader && has_torsional_link;
  for (RobotIndex k = 0; k < spec.robot_count(); ++k) linked_[k] = k != self && spec.linked(self, k);
  has_links_ = std::find(linked_.begin(), linked_.end(), true) != linked_.end();
}

std::optional<SafeStopReason> InputCheck::check(const ControlInput& input, ControlDiagnostics* diag) {
  if (!input.own.is_finite() || !std::isfinite(input.now_s)) return SafeStopReason::kOwnStateInvalid;
  const bool is_leader = self_ == spec_.leader;
  for (RobotIndex k = 0; k < spec_.robot_count(); ++k) {
    fresh_[k] = k != self_ && state_is_fresh(input.team[k], input.now_s, options_);
  }
  leader_fresh_ = is_leader || fresh_[spec_.leader];

  bool any_linked_fresh = false;
  for (RobotIndex k = 0; k < spec_.robot_count(); ++k) {
    endpoints_[k].reset();
    if (!linked_[k]) continue;
    if (fresh_[k]) {
      const RobotState& mate = *input.team[k];
      endpoints_[k] = LinkEndpoint{mate.T_world_robot.translation_m, mate.velocity_world_mps()};
      any_linked_fresh = true;
    } else {
      diag->stale_teammates.push_back(k);
    }
  }
  if (torsion_needs_leader_ && !leader_fresh_ && !linked_[spec_.leader]) diag->stale_teammates.push_back(spec_.leader);
  if (!diag->stale_teammates.empty() && options_.stale_teammate_policy == StaleTeammatePolicy::kBrake) {
    return SafeStopReason::kTeammateStale;
  }
  // A robot with no links at all (a formation of one) has nothing to wait for.
  if (has_links_ && !any_linked_fresh) return SafeStopReason::kNoFreshLink;
  endpoints_[self_] = LinkEndpoint{input.own.T_world_robot.translation_m, input.own.velocity_world_mps()};

  if (is_leader) {
    // A planner that cannot go on stops the leader outright: G_L = 0 alone would leave it
    // drifting on its followers' springs.
    diag->attraction = input.attraction;
    if (requires_stop(input.attraction.status)) return SafeStopReason::kPlannerStop;
  } else {
    // Without recent obstacle data a follower must not move.
    if (input.scan == nullptr) return SafeStopReason::kNoScan;
    if (!scan_is_fresh(*input.scan, input.now_s, options_)) return SafeStopReason::kScanStale;
  }
  return std::nullopt;
}

}  // namespace formation
