#pragma once

#include "formation/control/input_check.h"
#include "formation/control/link_detour.h"
#include "formation/control/safety_governor.h"
#include "formation/control/turn_round.h"

namespace formation {

/// Options of the per-robot control cycle (YAML `controller`), each stage's in its block.
struct ControllerOptions {
  /// Nominal control period [s], > 0. The first cycle integrates over it; later cycles
  /// integrate over the time since the previous cycle, clamped to (0, 3 periods].
  double control_period_s = 0.1;
  /// Bound on the total force F_i or F_L handed to the motion generator [N], > 0.
  double max_total_force_N = 40.0;
  /// Backing up, open point decided here: the paper's robots see ahead only (a 180-degree
  /// laser), and a backward force drove them backwards into walls they had never seen.
  /// When false (the default) the forward speed is held at or above 0, whatever
  /// RobotModel::limits.max_reverse_mps allows: a backward force slows and stops the robot,
  /// and its sideways part still turns it. True restores the paper's model.
  bool drive_backward = false;
  InputCheckOptions inputs;
  LinkDetourOptions link_detour;
  TurnRoundOptions turn_round;
  SafetyGovernorOptions governor;
};

}  // namespace formation
