#include "formation/control/braking_limit.h"

#include <algorithm>
#include <cmath>

namespace formation {
namespace {

// A turn in place is looked at a quarter turn ahead, in steps of a degree, and stops
// 3 degrees short of a point.
constexpr double kTurnHorizon_rad = M_PI / 2.0;
constexpr double kTurnStep_rad = M_PI / 180.0;
constexpr double kTurnMargin_rad = 3.0 * M_PI / 180.0;
// How far beyond the corners' circle a return still stops a relieved follower's turn in
// place, once a corner's bearing reaches it [m]: above the laser's 1 cm noise, since walls
// that no longer push a relieved follower back let it come closer to a corner.
constexpr double kReliefTurnBeyondCorners_m = 0.015;
// The stopping sweep keeps the footprint this far off a point [m]: the laser's 1 cm
// deviation, below what the caps keep (a corner swings 1.9 cm in the turn's 3 degrees), so
// that it acts only where their models of the motion fall short. It halves a cap this
// often to find the fastest clear one.
constexpr double kSweepMargin_m = 0.01;
constexpr int kSweepBisections = 6;
// Spacing of the points laid round a teammate's zone [m].
constexpr double kOutlineSpacing_m = 0.05;

// The curvature of a command [1/m]; 0 below the dead band, where the robot does not drive.
double curvature_of(const VelocityCommand& c, const MotionLimits& limits) {
  return c.linear_mps > limits.deadband_linear_mps ? c.angular_radps / c.linear_mps : 0.0;
}

}  // namespace

double stopping_speed(double room, double deceleration, double on_for_s) {
  const double aT = deceleration * on_for_s;
  return std::sqrt(aT * aT + 2.0 * deceleration * room) - aT;
}

double free_distance_ahead_m(const ScanPoints& points, std::initializer_list<double> curvatures_per_m,
                             const Footprint& footprint) {
  constexpr double horizon_m = BrakingLimit::kHorizon_m, step_m = BrakingLimit::kArcStep_m;
  double free_m = free_arc_length_m(points.points_robot_m, 0.0, footprint, horizon_m, step_m);
  // Straight ahead is counted already, and an arc given twice in a row is followed once.
  double previous_per_m = 0.0;
  for (const double curvature_per_m : curvatures_per_m) {
    if (curvature_per_m != 0.0 && curvature_per_m != previous_per_m) {
      free_m = std::min(free_m, free_arc_length_m(points.points_robot_m, curvature_per_m, footprint, horizon_m, step_m));
    }
    previous_per_m = curvature_per_m;
  }
  return free_m;
}

BrakingLimit::BrakingLimit(const BrakingLimitOptions& options, const RobotModel& robot)
    : options_(options), robot_(robot), recent_returns_(options.return_memory_s, kHorizon_m), sweep_(robot) {}

void BrakingLimit::gather(const ControlInput& input, const InputCheck& inputs, const LaserScan& placed_scan,
                          const MemoryFrame::Update& frame, double hold_s, ControlDiagnostics* diag) {
  const Pose2& T_world_robot = input.own.T_world_robot;
  const Footprint& footprint = robot_.footprint;
  const double a = robot_.limits.max_linear_accel_mps2;
  obstacles_.points_robot_m = diag->scan.kept.points_robot_m;
  // A teammate's zone: its footprint widened by the stop margin, or by k sigma of the two
  // estimates' difference when larger, and stretched along its heading over the way it
  // goes before it can have stopped.
  teammate_zones_.clear();
  for (RobotIndex k = 0; k < input.team.size(); ++k) {
    if (!inputs.fresh(k)) continue;
    const RobotState& mate = *input.team[k];
    const double speed_mps = mate.linear_velocity_mps;
    const double travel_m = speed_mps * (std::max(0.0, input.now_s - mate.stamp_s) + hold_s + robot_.command_latency_s) +
                            speed_mps * std::abs(speed_mps) / (2.0 * a);
    const double widening_m =
        std::max(options_.stop_margin_m,
                 options_.teammate_position_sigmas * std::hypot(input.own.position_sigma_m, mate.position_sigma_m));
    const Footprint teammate_zone{footprint.length_m + 2.0 * widening_m + std::abs(travel_m),
                                  footprint.width_m + 2.0 * widening_m};
    const Pose2& T_world_teammate = mate.T_world_robot;
    const Pose2 T_world_zone{T_world_teammate.transform_point({0.5 * travel_m, 0.0}), T_world_teammate.heading_rad};
    const Pose2 T_robot_zone{T_world_robot.inverse_transform_point(T_world_zone.translation_m),
                             T_world_zone.heading_rad - T_world_robot.heading_rad};
    append_footprint_outline(T_robot_zone, teammate_zone, kOutlineSpacing_m, &obstacles_.points_robot_m);
    teammate_zones_.push_back({T_robot_zone.rigid_transform(), teammate_zone});
  }
  // Ground the scan no longer shows, beside and behind the robot, is taken from the
  // remembered returns. A return on a teammate's zone is not remembered: the radio places
  // the teammate, and where it was is not where it is.
  recent_returns_.append_unseen(placed_scan, frame.T_memory_robot, &obstacles_.points_robot_m);
  static_returns_robot_m_.clear();
  for (const Eigen::Vector2d& p : diag->scan.kept.points_robot_m) {
    const bool on_teammate = std::any_of(teammate_zones_.begin(), teammate_zones_.end(), [&](const TeammateZone& zone) {
      return zone.footprint.covers(zone.T_robot_zone.inverse_transform_point(p));
    });
    if (!on_teammate) static_returns_robot_m_.push_back(p);
  }
  recent_returns_.record(static_returns_robot_m_, frame.T_memory_robot, input.scan->stamp_s, input.now_s);
  diag->memory_in_odometry_frame = frame.odometry;
  diag->remembered_returns = recent_returns_.size();
}

SpeedCaps BrakingLimit::limit(const ControlInput& input, const InputCheck& inputs, const LaserScan& placed_scan,
                              const MemoryFrame::Update& frame, const MotionGenerator& motion, double dt_s,
                              double hold_s, ControlDiagnostics* diag) {
  gather(input, inputs, placed_scan, frame, hold_s, diag);
  const MotionLimits& limits = robot_.limits;
  const Footprint& footprint = robot_.footprint;
  const std::vector<Eigen::Vector2d>& points = obstacles_.points_robot_m;
  const double a = limits.max_linear_accel_mps2;
  const Eigen::Vector2d& force_robot_N = diag->total_robot_N;
  SpeedCaps caps;

  // Turning in place swings the corners round: the yaw rate towards a point within their
  // reach stops short of it, going on for a control period and the actuators' lag first.
  const double alpha = limits.max_angular_accel_radps2;
  const double beyond_corners_m = diag->stall_relief ? kReliefTurnBeyondCorners_m : 0.0;
  diag->free_turn_left_rad = free_turn_angle_rad(points, 1.0, footprint, kTurnHorizon_rad, kTurnStep_rad, beyond_corners_m);
  diag->free_turn_right_rad = free_turn_angle_rad(points, -1.0, footprint, kTurnHorizon_rad, kTurnStep_rad, beyond_corners_m);
  // A command acts for its hold, after its latency, behind the actuators' lag.
  const double turn_on_s = hold_s + robot_.command_latency_s + robot_.actuator_time_constant_s;
  caps.max_left_radps = stopping_speed(std::max(0.0, diag->free_turn_left_rad - kTurnMargin_rad), alpha, turn_on_s);
  caps.max_right_radps = stopping_speed(std::max(0.0, diag->free_turn_right_rad - kTurnMargin_rad), alpha, turn_on_s);
  const auto speed_within = [&](double free_m) {
    return stopping_speed(std::max(0.0, free_m - options_.stop_margin_m), a, hold_s + robot_.command_latency_s);
  };
  const auto free_along = [&](double curvature_per_m) {
    return free_arc_length_m(points, curvature_per_m, footprint, kHorizon_m, kArcStep_m);
  };

  // A robot turns onto a new arc only if it can still stop on it from v - a dt, the least
  // speed it can have next cycle; else, while the arc it is on is longer, it holds that
  // arc's curvature.
  VelocityCommand next = motion.preview(force_robot_N, dt_s, caps).state;
  const double state_per_m = curvature_of(motion.state(), limits);
  const double reachable_mps = std::max(0.0, motion.state().linear_mps - a * dt_s);
  if (curvature_of(next, limits) != state_per_m && reachable_mps > 0.0) {
    const double next_free_m = free_along(curvature_of(next, limits));
    if (speed_within(next_free_m) < reachable_mps && free_along(state_per_m) > next_free_m) {
      if (curvature_of(next, limits) < state_per_m) {
        caps.max_right_radps = std::min(caps.max_right_radps, std::max(0.0, -state_per_m) * reachable_mps);
      } else {
        caps.max_left_radps = std::min(caps.max_left_radps, std::max(0.0, state_per_m) * reachable_mps);
      }
      next = motion.preview(force_robot_N, dt_s, caps).state;
    }
  }
  diag->free_distance_ahead_m = free_distance_ahead_m(obstacles_, {state_per_m, curvature_of(next, limits)}, footprint);
  caps.max_forward_mps = speed_within(diag->free_distance_ahead_m);
  // A cap that slows the robot while its turn rate stays tightens its arc: that arc is
  // followed as well. Straight ahead and the other two arcs are counted already.
  if (caps.max_forward_mps < next.linear_mps) {
    const double slowed_per_m = curvature_of(motion.preview(force_robot_N, dt_s, caps).state, limits);
    if (slowed_per_m != 0.0 && slowed_per_m != curvature_of(next, limits) &&
        slowed_per_m != curvature_of(motion.state(), limits)) {
      diag->free_distance_ahead_m = std::min(diag->free_distance_ahead_m, free_along(slowed_per_m));
      caps.max_forward_mps = speed_within(diag->free_distance_ahead_m);
    }
  }
  keep_sweep_clear(input, motion, force_robot_N, dt_s, hold_s, &caps, diag);
  return caps;
}

void BrakingLimit::keep_sweep_clear(const ControlInput& input, const MotionGenerator& motion,
                                    const Eigen::Vector2d& force_robot_N, double dt_s, double hold_s, SpeedCaps* caps,
                                    ControlDiagnostics* diag) const {
  const std::vector<Eigen::Vector2d>& points = obstacles_.points_robot_m;
  // The base answers late and behind its lag, still turning as it did: the forward cap,
  // then the turn's, come down until the way to rest under the whole command stays clear.
  const VelocityCommand velocity = input.own.velocity();
  const auto command_clear = [&](const VelocityCommand& command) {
    return sweep_.clear(points, velocity, motion.state(), command, robot_.command_latency_s, hold_s, kSweepMargin_m);
  };
  const auto swept_clear = [&](const SpeedCaps& trial) {
    return command_clear(motion.preview(force_robot_N, dt_s, trial).command);
  };
  // The largest cap in [0, from] whose command's way is clear (0 when none is).
  const auto largest_clear = [&](double SpeedCaps::*cap, double from) {
    SpeedCaps trial = *caps;
    trial.*cap = 0.0;
    if (!swept_clear(trial)) return 0.0;
    double clear = 0.0, blocked = from;
    for (int i = 0; i < kSweepBisections; ++i) {
      trial.*cap = 0.5 * (clear + blocked);
      (swept_clear(trial) ? clear : blocked) = trial.*cap;
    }
    return clear;
  };
  const VelocityCommand planned = motion.preview(force_robot_N, dt_s, *caps).command;
  if ((planned.linear_mps != 0.0 || planned.angular_radps != 0.0) && !command_clear(planned)) {
    diag->sweep_limited = true;
    if (planned.linear_mps > 0.0) caps->max_forward_mps = largest_clear(&SpeedCaps::max_forward_mps, planned.linear_mps);
    if (!swept_clear(*caps)) {
      double SpeedCaps::*turn = planned.angular_radps > 0.0 ? &SpeedCaps::max_left_radps : &SpeedCaps::max_right_radps;
      caps->*turn = largest_clear(turn, std::abs(planned.angular_radps));
    }
  }
}

double BrakingLimit::free_distance_back_m(double reach_m, double curvature_per_m) {
  mirrored_robot_m_.clear();
  // Mirrored front to back, the way back along an arc is the way ahead along the same arc.
  for (const Eigen::Vector2d& p : obstacles_.points_robot_m) mirrored_robot_m_.emplace_back(-p.x(), p.y());
  return free_arc_length_m(mirrored_robot_m_, curvature_per_m, robot_.footprint, reach_m + options_.stop_margin_m,
                           kArcStep_m) -
         options_.stop_margin_m;
}

}  // namespace formation
