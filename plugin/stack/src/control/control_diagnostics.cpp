#include "formation/control/control_diagnostics.h"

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

}  // namespace formation
