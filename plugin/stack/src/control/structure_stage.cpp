#include "formation/control/structure_stage.h"

namespace formation {

StructureStage::StructureStage(const FormationSpec& spec, const StructureGains& gains, const LinkDetourOptions& detour,
                               RobotIndex self, const Footprint& footprint)
    : spec_(spec), gains_(gains), self_(self), detour_(detour, spec, self, footprint) {}

void StructureStage::compute(const ControlInput& input, const InputCheck& inputs,
                             const std::vector<Eigen::Vector2d>& obstacles_robot_m, ControlDiagnostics* diag) {
  const bool is_leader = self_ == spec_.leader;
  // Torsional angles (eq. 3) are measured from the world's x axis, or from the leader's
  // heading. Under kLeaderHeading the leader feels no torsional force: the angles are in
  // its own frame, so its turning is its choice, not a deformation for the structure to
  // resist. Under kDropLinks with a stale leader the follower has no reference direction,
  // and its torsional links are dropped with the leader's.
  std::optional<double> reference_heading_rad;
  if (spec_.angle_reference == AngleReference::kWorld) {
    reference_heading_rad = 0.0;
  } else if (inputs.leader_fresh() && !is_leader) {
    reference_heading_rad = input.team[spec_.leader]->T_world_robot.heading_rad;
  }
  detour_.apply(inputs.endpoints(), input.own.T_world_robot, obstacles_robot_m, diag->stall_relief, &linear_endpoints_,
                &detoured_);
  compute_structure_force(spec_, gains_, self_, inputs.endpoints(), linear_endpoints_, detoured_, reference_heading_rad,
                          &diag->structure);
  if (!is_leader) diag->damping_world_N = body_damping_force_world(input.own.velocity_world_mps(), gains_);
}

}  // namespace formation
