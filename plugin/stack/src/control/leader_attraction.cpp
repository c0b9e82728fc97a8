#include "formation/control/leader_attraction.h"

namespace formation {

const char* to_string(AttractionStatus status) {
  switch (status) {
    case AttractionStatus::kNoGoal: return "no_goal";
    case AttractionStatus::kDriving: return "driving";
    case AttractionStatus::kGoalReached: return "goal_reached";
    case AttractionStatus::kGoalOutsideMap: return "goal_outside_map";
    case AttractionStatus::kGoalInObstacle: return "goal_in_obstacle";
    case AttractionStatus::kGoalUnreachable: return "goal_unreachable";
    case AttractionStatus::kNoScan: return "no_scan";
    case AttractionStatus::kStuck: return "stuck";
  }
  return "unknown";
}

bool requires_stop(AttractionStatus status) {
  return status != AttractionStatus::kNoGoal && status != AttractionStatus::kDriving &&
         status != AttractionStatus::kGoalReached;
}

}  // namespace formation
