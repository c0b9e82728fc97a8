#include "formation/control/plan_blockage.h"

#include <cstdio>

namespace formation {

const char* to_string(PlanBlockage::Kind kind) {
  switch (kind) {
    case PlanBlockage::Kind::kNarrowGap: return "narrow_gap";
    case PlanBlockage::Kind::kGoalEnclosed: return "goal_enclosed";
    case PlanBlockage::Kind::kStartEnclosed: return "start_enclosed";
  }
  return "narrow_gap";
}

std::string describe(const PlanBlockage& b) {
  char text[320];
  if (b.kind == PlanBlockage::Kind::kNarrowGap) {
    std::snprintf(text, sizeof text,
                  "from the leader at (%.2f, %.2f) m, %s a gap about %.2f m wide at (%.2f, %.2f) m (clearance "
                  "%.2f m); the planner needs more than %.2f m of clearance (its inflation radius): a gap of %.2f m "
                  "is always open to it",
                  b.from_world_m.x(), b.from_world_m.y(),
                  b.blocks_plan ? "the way is closed by" : "the way's narrowest place is", b.gap_width_m,
                  b.where_world_m.x(), b.where_world_m.y(), b.clearance_m, b.inflation_radius_m, b.needed_width_m);
  } else {
    std::snprintf(text, sizeof text,
                  "no free way joins the leader at (%.2f, %.2f) m and the goal: the %s lies in a region walled off "
                  "from (%.2f, %.2f) to (%.2f, %.2f) m",
                  b.from_world_m.x(), b.from_world_m.y(),
                  b.kind == PlanBlockage::Kind::kGoalEnclosed ? "goal" : "leader", b.region_min_world_m.x(),
                  b.region_min_world_m.y(), b.region_max_world_m.x(), b.region_max_world_m.y());
  }
  return text;
}

}  // namespace formation
