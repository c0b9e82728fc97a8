#pragma once

#include <optional>

#include "formation/control/command_hold.h"
#include "formation/control/control_cycle_config.h"
#include "formation/control/control_input.h"
#include "formation/control/environment_stage.h"
#include "formation/control/input_check.h"
#include "formation/control/memory_frame.h"
#include "formation/control/safety_governor.h"
#include "formation/control/structure_stage.h"
#include "formation/control/turn_round.h"
#include "formation/motion/motion_generator.h"

namespace formation {

/// One robot's control cycle (paper, sections III-V and Fig. 1), a pipeline of named
/// stages, each with its own options:
///
///   InputCheck -> EnvironmentStage (scan pipeline) -> SafetyGovernor's assessment (giving
///   way, stall relief) -> StructureStage (SD_i, D_i; eq. 1-4; a stalled follower's links
///   detoured round what it knows of) -> EnvironmentStage (E_i; eq. 7-9) -> total force,
///   saturated -> SafetyGovernor's caps (braking limit, give-way) -> MotionGenerator
///   (eq. 10-11) -> (v, w).
///
/// Follower: F_i = SD_i + D_i + E_i (eq. 5). Leader: F_L = G_L + SD_L (eq. 6), G_L from
/// ControlInput::attraction. When InputCheck finds the inputs unusable the robot brakes to
/// a stop at its acceleration limits and reports why (SafeStopReason). The same object
/// runs in the harness and in the Player driver, through RobotCycle.
class FormationController {
 public:
  /// `config` must come from the config loader (validated); `self` < robot count.
  FormationController(const ControlCycleConfig& config, RobotIndex self);

  /// Runs one cycle. `out` is overwritten; its storage is reused across cycles.
  void step(const ControlInput& input, ControlOutput* out);

  RobotIndex self() const { return self_; }
  bool is_leader() const { return self_ == leader_; }
  const MotionGenerator& motion_generator() const { return motion_; }

 private:
  // The period this cycle integrates over [s]: the time since the last cycle, a nominal
  // period for the first, a repeated or backwards stamp, and at most three periods. The
  // interval itself goes to the command hold.
  double advance_clock(double now_s);
  // The robot's pose in the memory's frame this cycle; on a change or jump of the frame,
  // every stage forgets what it remembers in it.
  MemoryFrame::Update update_memory_frame(const ControlInput& input);
  // The pose (world) the robot will have when this cycle's command acts, after its latency
  // and the actuators' lag, its base answering the previous command meanwhile
  // (pose_after): the total force is turned into this frame, since the robot turns on
  // while the command is on its way.
  Pose2 T_world_acting(const ControlInput& input) const;
  void brake(SafeStopReason reason, ControlOutput* out);

  RobotIndex self_;
  RobotIndex leader_;
  std::size_t robot_count_;
  double control_period_s_;
  double max_total_force_N_;
  RobotModel robot_;
  InputCheck inputs_;
  StructureStage structure_;
  EnvironmentStage environment_;
  MemoryFrame memory_frame_;
  SafetyGovernor governor_;
  MotionGenerator motion_;
  TurnRound turn_round_;
  CommandHold command_hold_;
  std::optional<double> last_cycle_s_;
  std::vector<Eigen::Vector2d> known_obstacles_robot_m_;  // storage reused
};

}  // namespace formation
