#include "formation/control/control_diagnostics.h"

#include <limits>

namespace formation {

const char* to_string(SafeStopReason reason) {
  switch (reason) {
    case SafeStopReason::kNone: return "none";
    case SafeStopReason::kOwnStateInvalid: return "own_state_invalid";
    case SafeStopReason::kNoScan: return "no_scan";
    case SafeStopReason::kScanStale: return "scan_stale";
    case SafeStopReason::kTeammateStale: return "teammate_stale";
    case SafeStopReason::kNoFreshLink: return "no_fresh_link";
    case SafeStopReason::kPlannerStop: return "planner_stop";
  }
  return "unknown";
}

void ControlDiagnostics::reset(double cycle_dt_s, bool leader, std::size_t returns_remembered) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  dt_s = cycle_dt_s;
  is_leader = leader;
  safe_stop = SafeStopReason::kNone;
  stale_teammates.clear();
  structure.total_world_N.setZero();
  structure.links.clear();
  damping_world_N.setZero();
  environment_world_N.setZero();
  environment.clear();
  scan.clear();
  attraction = Attraction{};
  total_world_N.setZero();
  total_robot_N.setZero();
  total_saturated = false;
  free_distance_ahead_m = kInfinity;
  free_turn_left_rad = kInfinity;
  free_turn_right_rad = kInfinity;
  sweep_limited = false;
  memory_in_odometry_frame = false;
  remembered_returns = returns_remembered;
  giving_way = false;
  stall_relief = false;
  turning_round = false;
  stall_back_off = false;
  back_off_room_m = kInfinity;
  back_off_curvature_per_m = 0.0;
}

}  // namespace formation
