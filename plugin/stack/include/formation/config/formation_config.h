#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "formation/control/control_cycle_config.h"
#include "formation/control/straight_line_attraction.h"
#include "formation/planning/planner_reactor_options.h"

namespace formation {

/// Everything the formation stack is configured with, as typed and validated values.
/// Built in one place, load_formation_config(); every default is the struct's own.
struct FormationConfig : ControlCycleConfig {
  StraightLineAttractionOptions attraction;
  /// The leader's planner-reactor (section III-B).
  PlannerReactorOptions planner;
};

}  // namespace formation
