#pragma once

namespace formation {

/// What a robot does when a teammate it is linked to goes stale.
enum class StaleTeammatePolicy {
  /// Brake to a stop at the acceleration limits until every linked teammate is fresh
  /// again (the default: a spring force from a position seen long ago is never applied).
  kBrake,
  /// Drop the links to stale teammates and go on with the fresh ones; brake when no
  /// fresh link is left. For teams that must keep moving when one robot is lost.
  kDropLinks,
};

/// Options of the per-robot control cycle.
struct ControllerOptions {
  /// Nominal control period [s], > 0. The first cycle integrates over it; later cycles
  /// integrate over the time since the previous cycle, clamped to (0, 3 periods].
  double control_period_s = 0.1;
  /// A teammate state older than this is stale [s], > 0.
  double teammate_timeout_s = 1.0;
  /// A follower whose newest scan is older than this brakes (no obstacle data) [s], > 0.
  double scan_timeout_s = 0.5;
  StaleTeammatePolicy stale_teammate_policy = StaleTeammatePolicy::kBrake;
  /// Bound on the total force F_i or F_L handed to the motion generator [N], > 0.
  double max_total_force_N = 40.0;
};

}  // namespace formation
