#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/control/control_input.h"
#include "formation/control/input_check.h"
#include "formation/control/link_detour.h"
#include "formation/structure/formation_spec.h"
#include "formation/structure/structure_gains.h"

namespace formation {

/// The cycle's second stage: the virtual structure's forces on this robot, SD_i (eq. 1-3)
/// from its links to the fresh teammates InputCheck let through, and, for a follower, the
/// damping of its own velocity D_i (eq. 4). A stalled follower's linear link whose
/// straight line is blocked pulls along the teammate's trail (LinkDetour). Options:
/// StructureGains (YAML `gains`) and LinkDetourOptions (`controller.link_detour`).
class StructureStage {
 public:
  StructureStage(const FormationSpec& spec, const StructureGains& gains, const LinkDetourOptions& detour,
                 RobotIndex self, const Footprint& footprint);

  /// Writes diag->structure and diag->damping_world_N (world, N) for `input`, whose
  /// teammates `inputs` has checked this cycle. `obstacles_robot_m`: what the robot knows
  /// of round it this cycle (robot frame, m; empty without a scan); the links detour when
  /// diag->stall_relief is set.
  void compute(const ControlInput& input, const InputCheck& inputs, const std::vector<Eigen::Vector2d>& obstacles_robot_m,
               ControlDiagnostics* diag);

 private:
  FormationSpec spec_;
  StructureGains gains_;
  RobotIndex self_;
  LinkDetour detour_;
  std::vector<std::optional<LinkEndpoint>> linear_endpoints_;  // storage reused
  std::vector<bool> detoured_;
};

}  // namespace formation
