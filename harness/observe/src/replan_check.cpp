// The blocked street: a replan took the leader's global path off it.
#include "observation_checks.h"

namespace harness {
namespace {

bool crosses(const std::vector<Eigen::Vector2d>& path_world_m, const Zone& zone) {
  for (const Eigen::Vector2d& point : path_world_m) {
    if (zone.contains(point)) return true;
  }
  return false;
}

}  // namespace

void add_replan_check(const CheckInput& in, std::vector<Observation>* out) {
  if (!in.spec.blocked_street) return;
  const Zone& street = *in.spec.blocked_street;
  const std::vector<PlanRecord>& plans = in.result.plans;
  std::size_t off_street = 0;
  double first_time = -1.0;
  for (std::size_t k = 1; k < plans.size(); ++k) {
    if (crosses(plans[k - 1].global_path_world_m, street) && !crosses(plans[k].global_path_world_m, street)) {
      if (off_street++ == 0) first_time = plans[k].time_s;
    }
  }
  const bool first_plan_uses_it = !plans.empty() && crosses(plans.front().global_path_world_m, street);
  out->push_back({"replans_around:" + street.name,
                  "the leader's first plan uses " + street.name + " and at least one replan takes the plan off it",
                  first_plan_uses_it && off_street > 0,
                  {{"replans", static_cast<double>(in.result.replans), ""},
                   {"replans_off_the_street", static_cast<double>(off_street), ""},
                   {"first_such_replan_at", first_time, "s"}}});
}

}  // namespace harness
