#pragma once

#include "formation/control/control_input.h"
#include "formation/control/input_check.h"
#include "formation/structure/formation_spec.h"
#include "formation/structure/structure_gains.h"

namespace formation {

/// The cycle's second stage: the virtual structure's forces on this robot, SD_i (eq. 1-3)
/// from its links to the fresh teammates InputCheck let through, and, for a follower, the
/// damping of its own velocity D_i (eq. 4). Options: StructureGains (YAML `gains`).
class StructureStage {
 public:
  StructureStage(const FormationSpec& spec, const StructureGains& gains, RobotIndex self);

  /// Writes diag->structure and diag->damping_world_N (world, N) for `input`, whose
  /// teammates `inputs` has checked this cycle.
  void compute(const ControlInput& input, const InputCheck& inputs, ControlDiagnostics* diag) const;

 private:
  FormationSpec spec_;
  StructureGains gains_;
  RobotIndex self_;
};

}  // namespace formation
