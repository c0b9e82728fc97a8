// The observations every experiment shares: no collision, the goal reached, the compute
// time of a control cycle against the paper's budget.
#include <cmath>

#include "observation_checks.h"

namespace harness {

void add_run_checks(const CheckInput& in, std::vector<Observation>* out) {
  const RunResult& r = in.result;
  const double clearance = std::isfinite(r.min_clearance_m) ? r.min_clearance_m : -1.0;
  out->push_back({"collision_free",
                  "no footprint touches a wall, a person or another footprint at any physics step (FCL)",
                  r.verified && r.collision_free,
                  {{"min_clearance", clearance, "m"},
                   {"min_clearance_time", r.min_clearance_time_s, "s"},
                   {"min_inter_robot_distance", std::isfinite(r.min_inter_robot_distance_m) ? r.min_inter_robot_distance_m : -1.0, "m"}}});
  out->push_back({"goal_reached",
                  "the leader reaches the goal",
                  r.goal_reached,
                  {{"time_to_goal", r.time_to_goal_s, "s"}, {"sim_time", r.sim_time_s, "s"}}});
  out->push_back({"control_cycle_within_budget",
                  "the largest compute time of one control cycle of the whole team stays within the paper's " +
                      format_number(1000.0 * in.spec.control_budget_s, 0) + " ms",
                  r.max_control_cycle_compute_s <= in.spec.control_budget_s,
                  {{"max_control_cycle_compute", 1000.0 * r.max_control_cycle_compute_s, "ms"},
                   {"budget", 1000.0 * in.spec.control_budget_s, "ms"}}});
}

}  // namespace harness
