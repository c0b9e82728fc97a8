#include "formation/control/formation_controller.h"

#include <algorithm>
#include <stdexcept>

#include "formation/common/saturation.h"
#include "formation/robot/base_response.h"

namespace formation {
namespace {

// The motion generator's limits: the robot's own, with no reverse unless the robot may
// drive backward (ControllerOptions::drive_backward).
MotionLimits generator_limits(const ControlCycleConfig& config) {
  MotionLimits limits = config.robot.limits;
  if (!config.controller.drive_backward) limits.max_reverse_mps = 0.0;
  return limits;
}

// A robot that drives backward follows a force behind it backwards: it has no turn round.
TurnRoundOptions turn_round_options(const ControlCycleConfig& config) {
  TurnRoundOptions options = config.controller.turn_round;
  options.enabled = options.enabled && !config.controller.drive_backward;
  return options;
}

}  // namespace

FormationController::FormationController(const ControlCycleConfig& config, RobotIndex self)
    : self_(self),
      leader_(config.formation.leader),
      robot_count_(config.formation.robot_count()),
      control_period_s_(config.controller.control_period_s),
      max_total_force_N_(config.controller.max_total_force_N),
      robot_(config.robot),
      inputs_(config.formation, self, config.controller.inputs),
      structure_(config.formation, config.gains, config.controller.link_detour, self, config.robot.footprint),
      environment_(config.scan, config.environment),
      governor_(config.controller.governor, config.formation, config.shape_offsets_leader_m, self, config.robot),
      motion_(config.robot.dynamics, generator_limits(config)),
      turn_round_(turn_round_options(config), config.controller.max_total_force_N),
      command_hold_(config.controller.control_period_s) {}

double FormationController::advance_clock(double now_s) {
  double dt_s = last_cycle_s_ ? now_s - *last_cycle_s_ : control_period_s_;
  if (last_cycle_s_) command_hold_.record_interval(dt_s);
  if (!(dt_s > 0.0)) dt_s = control_period_s_;
  dt_s = std::min(dt_s, 3.0 * control_period_s_);
  last_cycle_s_ = now_s;
  return dt_s;
}

Pose2 FormationController::T_world_acting(const ControlInput& input) const {
  const double acting_after_s = robot_.command_latency_s + robot_.actuator_time_constant_s;
  const double turn_rad = pose_after(robot_, input.own.velocity(), motion_.state(), acting_after_s).heading_rad;
  const Pose2& T_world_robot = input.own.T_world_robot;
  return Pose2{T_world_robot.translation_m, T_world_robot.heading_rad + turn_rad};
}

MemoryFrame::Update FormationController::update_memory_frame(const ControlInput& input) {
  const MemoryFrame::Update frame = memory_frame_.update(input, robot_.limits);
  if (frame.forget) {
    governor_.forget();
    environment_.forget();
  }
  return frame;
}

void FormationController::brake(SafeStopReason reason, ControlOutput* out) {
  out->diagnostics.safe_stop = reason;
  out->diagnostics.motion = motion_.brake(out->diagnostics.dt_s);
  out->command = out->diagnostics.motion.command;
}

void FormationController::step(const ControlInput& input, ControlOutput* out) {
  if (input.team.size() != robot_count_) {
    throw std::invalid_argument("ControlInput::team must hold one slot per robot of the formation");
  }
  ControlDiagnostics& diag = out->diagnostics;
  diag.reset(advance_clock(input.now_s), is_leader(), governor_.remembered_returns());

  if (const std::optional<SafeStopReason> stop = inputs_.check(input, &diag)) return brake(*stop, out);
  const Pose2& T_world_robot = input.own.T_world_robot;

  // A follower's scan, and the leader's when the governor uses it (its planner has its own).
  const LaserScan* scan = nullptr;
  MemoryFrame::Update frame;
  if (!is_leader() || (governor_.braking_limit_on() && input.scan != nullptr)) {
    frame = update_memory_frame(input);
    scan = &environment_.perceive(*input.scan, frame, input.own.velocity(), &diag.scan);
  }
  // Giving way and stall relief are decided first: a stalled follower's links detour.
  if (!is_leader()) governor_.assess(input, inputs_, frame, &diag);
  known_obstacles_robot_m_.clear();
  if (scan != nullptr && diag.stall_relief) {
    known_obstacles_robot_m_ = diag.scan.kept.points_robot_m;
    governor_.append_remembered_unseen(*scan, frame, &known_obstacles_robot_m_);
  }
  structure_.compute(input, inputs_, known_obstacles_robot_m_, &diag);

  // F_L = G_L + SD_L (eq. 6); F_i = SD_i + D_i + E_i (eq. 5).
  Eigen::Vector2d total_world_N = diag.structure.total_world_N;
  if (is_leader()) {
    total_world_N += input.attraction.force_world_N;
  } else {
    std::optional<LeaderView> leader_view;
    if (inputs_.leader_fresh()) {
      const Pose2& T_world_leader = input.team[leader_]->T_world_robot;
      leader_view = LeaderView{T_world_robot.inverse_transform_point(T_world_leader.translation_m),
                               T_world_leader.heading_rad - T_world_robot.heading_rad};
    }
    environment_.compute(diag.scan, leader_view, diag.stall_relief, &diag.environment);
    diag.environment_world_N = T_world_robot.rotate_to_parent(diag.environment.total_robot_N);
    total_world_N += diag.damping_world_N + diag.environment_world_N;
  }
  const SaturatedVector total = saturate_norm(total_world_N, max_total_force_N_);
  diag.total_world_N = total.value;
  diag.total_saturated = total.saturated;
  diag.total_robot_N = T_world_acting(input).rotate_to_child(total.value);
  if (!is_leader()) {
    diag.total_robot_N = turn_round_.apply(diag.total_robot_N, input.now_s, !diag.giving_way);
    diag.turning_round = turn_round_.turning();
  }

  const double hold_s = command_hold_.hold_s();
  const SpeedCaps caps = governor_.limit(input, inputs_, scan, frame, motion_, diag.dt_s, hold_s, &diag);
  if (const std::optional<SafetyGovernor::BackOff> back_off =
          governor_.back_off(input, frame, scan != nullptr, hold_s, &diag)) {
    diag.motion = motion_.back_up(back_off->speed_mps, back_off->curvature_per_m, diag.dt_s);
  } else {
    diag.motion = motion_.advance(diag.total_robot_N, diag.dt_s, caps);
  }
  out->command = diag.motion.command;
}

}  // namespace formation
