#include "formation/control/formation_controller.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

#include "formation/common/angle.h"
#include "formation/common/saturation.h"

namespace formation {
namespace {

// How far along its arc the braking-distance limit looks [m]: beyond a Pioneer's stopping
// distance from full speed, 0.7^2 / (2 * 0.5) m, plus a stop margin.
constexpr double kBrakingHorizon_m = 1.5;
// Step along the arc [m]: the free distance errs short by less than this.
constexpr double kArcStep_m = 0.02;

// How far a turn in place is looked at, its step, and the angle kept free [rad]: a quarter
// turn, a degree, 3 degrees.
constexpr double kTurnHorizon_rad = M_PI / 2.0;
constexpr double kTurnStep_rad = M_PI / 180.0;
constexpr double kTurnMargin_rad = 3.0 * M_PI / 180.0;
// How far beyond the corners' circle a return still stops a relieved follower's turn in
// place, once a corner's bearing reaches it [m]: above the laser's 1 cm noise. Beside the
// narrow passage's zone corner, the nearest map pixel lies 2 to 3 mm inside the 0.357 m
// circle; the laser, with its noise, rarely put a return there, and with the funnel's
// walls no longer pushing it back, the right follower turning on the spot swung its
// corner into it (5 seeds of 1000).
constexpr double kReliefTurnBeyondCorners_m = 0.015;

// The own track a backing-off follower may drive back over (OwnTrack): poses 2 cm or 2
// degrees apart, the newest 300 of them (half a metre of straight track takes 25, a
// half turn on the spot 90).
constexpr std::size_t kTrackCapacity = 300;
constexpr double kTrackSpacing_m = 0.02;
constexpr double kTrackSpacing_rad = 2.0 * M_PI / 180.0;

// How far beyond what the robot can drive between two cycles its pose in the memory's
// frame may move before the memory counts it as a jump of the frame and forgets [m, rad]:
// well above a localisation's noise of a few centimetres and degrees, well below a
// relocalisation's or an odometry reset's jump.
constexpr double kMemoryJump_m = 0.25;
constexpr double kMemoryJump_rad = 20.0 * M_PI / 180.0;

// The speed v that stops within `room` when the robot goes on at v for `on_for_s` [s] (a
// control period; for a turn, plus the actuators' time constant) before it decelerates at
// `deceleration`: v T + v^2 / (2 a) = room. Linear (room m, a m/s^2, v m/s) or angular
// (rad, rad/s^2, rad/s).
double stopping_speed(double room, double deceleration, double on_for_s) {
  const double aT = deceleration * on_for_s;
  return std::sqrt(aT * aT + 2.0 * deceleration * room) - aT;
}

// Spacing of the points laid round a teammate's footprint for the braking limit [m].
constexpr double kOutlineSpacing_m = 0.05;

// Appends points along the outline of a footprint placed at T_robot_teammate (this robot's
// frame), no more than kOutlineSpacing_m apart.
void append_footprint_outline(const Pose2& T_robot_teammate, const Footprint& footprint,
                              std::vector<Eigen::Vector2d>* points_robot_m) {
  const double hl = 0.5 * footprint.length_m, hw = 0.5 * footprint.width_m;
  const Eigen::Vector2d corners[4] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d& a = corners[c];
    const Eigen::Vector2d& b = corners[(c + 1) % 4];
    const int steps = static_cast<int>(std::ceil((b - a).norm() / kOutlineSpacing_m));
    for (int i = 0; i < steps; ++i) {
      points_robot_m->push_back(T_robot_teammate.transform_point(a + (b - a) * (static_cast<double>(i) / steps)));
    }
  }
}

// The motion generator's limits: the robot's own, with no reverse unless the robot may
// drive backward (ControllerOptions::drive_backward).
MotionLimits generator_limits(const FormationConfig& config) {
  MotionLimits limits = config.motion_limits;
  if (!config.controller.drive_backward) limits.max_reverse_mps = 0.0;
  return limits;
}

}  // namespace

double free_distance_ahead_m(const ScanPoints& points, std::initializer_list<double> curvatures_per_m,
                             const ControllerOptions& options) {
  const Footprint footprint{options.footprint_length_m, options.footprint_width_m};
  double free_m = free_arc_length_m(points.points_robot_m, 0.0, footprint, kBrakingHorizon_m, kArcStep_m);
  // Straight ahead is counted already, and an arc given twice in a row is followed once.
  double previous_per_m = 0.0;
  for (const double curvature_per_m : curvatures_per_m) {
    if (curvature_per_m != 0.0 && curvature_per_m != previous_per_m) {
      free_m = std::min(free_m, free_arc_length_m(points.points_robot_m, curvature_per_m, footprint,
                                                  kBrakingHorizon_m, kArcStep_m));
    }
    previous_per_m = curvature_per_m;
  }
  return free_m;
}

bool scan_is_fresh(const LaserScan& scan, double now_s, const ControllerOptions& options) {
  return std::isfinite(scan.stamp_s) && std::abs(now_s - scan.stamp_s) <= options.scan_timeout_s;
}

const LaserScan* leader_scan_if_fresh(const LaserScan* scan, double now_s, const ControllerOptions& options) {
  return scan != nullptr && scan_is_fresh(*scan, now_s, options) ? scan : nullptr;
}

FormationController::FormationController(const FormationConfig& config, RobotIndex self)
    : config_(config),
      self_(self),
      scan_pipeline_(config.scan),
      motion_(config.motion_model, generator_limits(config)),
      recent_returns_(config.controller.return_memory_s, kBrakingHorizon_m),
      own_track_(kTrackCapacity, kTrackSpacing_m, kTrackSpacing_rad),
      endpoints_(config.formation.robot_count()),
      linked_(config.formation.robot_count(), false),
      stall_relief_(config.controller.stall),
      environment_options_(config.environment) {
  for (RobotIndex k = 0; k < config_.formation.robot_count(); ++k) {
    linked_[k] = k != self && config_.formation.linked(self, k);
  }
  for (const TorsionalLink& link : config_.formation.torsional_links) {
    has_torsional_link_ |= link.a == self || link.b == self;
  }
}

bool FormationController::gives_way(const ControlInput& input, const Pose2& T_world_robot) const {
  const ControllerOptions& options = config_.controller;
  // "Beside" is judged along the formation's way, the leader's heading, when the leader is
  // fresh: a follower turned towards its neighbour would otherwise see it "ahead".
  Pose2 frame = T_world_robot;
  const std::optional<RobotState>& leader = input.team[config_.formation.leader];
  if (is_fresh(leader, input.now_s)) frame.heading_rad = leader->T_world_robot.heading_rad;
  for (RobotIndex k = 0; k < self_; ++k) {
    if (k == config_.formation.leader || !is_fresh(input.team[k], input.now_s)) continue;
    const Eigen::Vector2d q = frame.inverse_transform_point(input.team[k]->T_world_robot.translation_m);
    if (q.x() < options.give_way_ahead_m && q.x() > -options.give_way_behind_m && std::abs(q.y()) < options.give_way_side_m) {
      return true;
    }
  }
  return false;
}

Pose2 FormationController::track_memory_frame(const ControlInput& input) {
  // The memory's frame is the robot's odometry when it has one, so that the
  // localisation's noise (1 cm at the default levels) does not move remembered walls from
  // cycle to cycle: beside a wall behind the laser's view, the free turn computed from
  // them jumped by up to 26 degrees between cycles, and a follower turned in those bursts
  // (narrow passage, seed 274, with the funnel's walls pushing only across the way). A
  // change of frame, or a jump in it faster than the robot can move (an odometry reset, a
  // relocalisation), forgets what the memory holds and where a held scan was first seen.
  const bool has_odometry = input.T_odom_robot.has_value() && input.T_odom_robot->is_finite();
  const MemoryFrame frame = has_odometry ? MemoryFrame::kOdometry : MemoryFrame::kWorld;
  const Pose2& T_memory_robot = has_odometry ? *input.T_odom_robot : input.own.T_world_robot;
  bool forget = frame != memory_frame_;
  if (!forget) {
    const double elapsed_s = std::max(0.0, input.now_s - memory_pose_last_s_);
    const double reach_m = config_.motion_limits.max_forward_mps * elapsed_s + kMemoryJump_m;
    const double turn_rad = config_.motion_limits.max_angular_radps * elapsed_s + kMemoryJump_rad;
    forget = (T_memory_robot.translation_m - T_memory_robot_last_.translation_m).norm() > reach_m ||
             std::abs(wrap_angle(T_memory_robot.heading_rad - T_memory_robot_last_.heading_rad)) > turn_rad;
  }
  if (forget) {
    recent_returns_.clear();
    own_track_.clear();
    held_scan_.forget();
  }
  memory_frame_ = frame;
  T_memory_robot_last_ = T_memory_robot;
  memory_pose_last_s_ = input.now_s;
  return T_memory_robot;
}

bool FormationController::is_fresh(const std::optional<RobotState>& state, double now_s) const {
  if (!state || !state->is_finite()) return false;
  // A stamp from the future beyond the timeout means the clocks disagree: as unusable as
  // an old one.
  return std::abs(now_s - state->stamp_s) <= config_.controller.teammate_timeout_s;
}

void FormationController::brake(SafeStopReason reason, ControlOutput* out) {
  out->diagnostics.safe_stop = reason;
  out->diagnostics.motion = motion_.brake(out->diagnostics.dt_s);
  out->command = out->diagnostics.motion.command;
}

void FormationController::step(const ControlInput& input, ControlOutput* out) {
  ControlDiagnostics& diag = out->diagnostics;
  const FormationSpec& spec = config_.formation;
  if (input.team.size() != spec.robot_count()) {
    throw std::invalid_argument("ControlInput::team must hold one slot per robot of the formation");
  }
  const ControllerOptions& options = config_.controller;

  const double period_s = options.control_period_s;
  double dt_s = last_cycle_s_ ? input.now_s - *last_cycle_s_ : period_s;
  // A repeated or backwards time stamp still advances by a nominal period; a long pause
  // is not integrated as one huge step.
  if (!(dt_s > 0.0)) dt_s = period_s;
  dt_s = std::min(dt_s, 3.0 * period_s);
  last_cycle_s_ = input.now_s;

  diag.dt_s = dt_s;
  diag.is_leader = is_leader();
  diag.safe_stop = SafeStopReason::kNone;
  diag.stale_teammates.clear();
  diag.structure.total_world_N.setZero();
  diag.structure.links.clear();
  diag.damping_world_N.setZero();
  diag.environment_world_N.setZero();
  diag.environment.clear();
  diag.scan.clear();
  diag.attraction = Attraction{};
  diag.total_world_N.setZero();
  diag.total_robot_N.setZero();
  diag.total_saturated = false;
  diag.free_distance_ahead_m = std::numeric_limits<double>::infinity();
  diag.free_turn_left_rad = std::numeric_limits<double>::infinity();
  diag.free_turn_right_rad = std::numeric_limits<double>::infinity();
  diag.giving_way = false;
  diag.stall_relief = false;
  diag.stall_back_off = false;
  diag.back_off_room_m = std::numeric_limits<double>::infinity();
  diag.memory_in_odometry_frame = false;
  diag.remembered_returns = recent_returns_.size();

  if (!input.own.is_finite() || !std::isfinite(input.now_s)) {
    brake(SafeStopReason::kOwnStateInvalid, out);
    return;
  }
  const Pose2& T_world_robot = input.own.T_world_robot;

  // Teammates: which linked ones are fresh. With the leader-heading reference, a
  // follower's torsional links also depend on the leader's state.
  const bool torsion_needs_leader = spec.angle_reference == AngleReference::kLeaderHeading &&
                                    !is_leader() && has_torsional_link_;
  const bool leader_fresh = is_leader() || is_fresh(input.team[spec.leader], input.now_s);
  bool any_linked_fresh = false;
  for (RobotIndex k = 0; k < spec.robot_count(); ++k) {
    endpoints_[k].reset();
    if (!linked_[k]) continue;
    if (is_fresh(input.team[k], input.now_s)) {
      const RobotState& mate = *input.team[k];
      endpoints_[k] = LinkEndpoint{mate.T_world_robot.translation_m, mate.velocity_world_mps()};
      any_linked_fresh = true;
    } else {
      diag.stale_teammates.push_back(k);
    }
  }
  if (torsion_needs_leader && !leader_fresh && !linked_[spec.leader]) {
    diag.stale_teammates.push_back(spec.leader);
  }
  if (!diag.stale_teammates.empty() && options.stale_teammate_policy == StaleTeammatePolicy::kBrake) {
    brake(SafeStopReason::kTeammateStale, out);
    return;
  }
  if (!any_linked_fresh) {
    brake(SafeStopReason::kNoFreshLink, out);
    return;
  }
  endpoints_[self_] = LinkEndpoint{T_world_robot.translation_m, input.own.velocity_world_mps()};

  // SD_i (eq. 1). Under kDropLinks with a stale leader the torsional links have no
  // reference direction and are dropped with the leader's links.
  // Under kLeaderHeading the leader feels no torsional force: the angles are measured in
  // its own frame, so its turning is its choice, not a deformation for the structure to
  // resist (a torsional reaction on the leader held it against every turn with up to the
  // link bound, more than its turning force). Its linear links still drag it.
  std::optional<double> reference_heading_rad;
  if (spec.angle_reference == AngleReference::kWorld) {
    reference_heading_rad = 0.0;
  } else if (leader_fresh && !is_leader()) {
    reference_heading_rad = input.team[spec.leader]->T_world_robot.heading_rad;
  }
  compute_structure_force(spec, config_.gains, self_, endpoints_, reference_heading_rad,
                          &diag.structure);

  // The scan this cycle goes by, a held one placed where its returns are now (HeldScan),
  // and the robot's pose in the frame of the memory of returns; set once no safe stop
  // ends the cycle early.
  const LaserScan* scan = nullptr;
  Pose2 T_memory_robot;
  bool giving_way = false;  // followers
  StallResponse stall = StallResponse::kNone;
  Eigen::Vector2d total_world_N = diag.structure.total_world_N;
  if (is_leader()) {
    // F_L = G_L + SD_L (eq. 6). A planner that cannot go on stops the leader outright:
    // G_L = 0 alone would leave it drifting on its followers' springs.
    diag.attraction = input.attraction;
    if (requires_stop(input.attraction.status)) {
      brake(SafeStopReason::kPlannerStop, out);
      return;
    }
    total_world_N += input.attraction.force_world_N;
  } else {
    // F_i = SD_i + D_i + E_i (eq. 5). Without recent obstacle data a follower must not move.
    if (input.scan == nullptr) {
      brake(SafeStopReason::kNoScan, out);
      return;
    }
    if (!scan_is_fresh(*input.scan, input.now_s, options)) {
      brake(SafeStopReason::kScanStale, out);
      return;
    }
    diag.damping_world_N = body_damping_force_world(input.own.velocity_world_mps(), config_.gains);

    T_memory_robot = track_memory_frame(input);
    // The own track is read only by a back-off.
    if (options.stall_relief && options.stall.back_off) own_track_.record(T_memory_robot);
    scan = &held_scan_.place(*input.scan, T_memory_robot);
    scan_pipeline_.process(*scan, &diag.scan);
    std::optional<LeaderView> leader_view;
    if (leader_fresh) {
      const Pose2& T_world_leader = input.team[spec.leader]->T_world_robot;
      leader_view = LeaderView{T_world_robot.inverse_transform_point(T_world_leader.translation_m),
                               T_world_leader.heading_rad - T_world_robot.heading_rad};
    }
    giving_way = options.give_way && gives_way(input, T_world_robot);
    if (options.stall_relief) stall = stall_relief_.update(input.now_s, T_world_robot.translation_m, giving_way);
    diag.stall_relief = stall == StallResponse::kRelief;
    environment_options_.past_walls_push_only_across = diag.stall_relief;
    compute_environment_force(diag.scan.segments_robot, leader_view, environment_options_, &diag.environment);
    diag.environment_world_N = T_world_robot.rotate_to_parent(diag.environment.total_robot_N);
    total_world_N += diag.damping_world_N + diag.environment_world_N;
  }

  const SaturatedVector total = saturate_norm(total_world_N, options.max_total_force_N);
  diag.total_world_N = total.value;
  diag.total_saturated = total.saturated;
  diag.total_robot_N = T_world_robot.rotate_to_child(total.value);
  SpeedCaps caps;
  // The leader's scan went to its planner; its points are needed here as well. (A leader
  // with no scan has been stopped by its planner already.)
  if (is_leader() && options.braking_limit && input.scan != nullptr) {
    T_memory_robot = track_memory_frame(input);
    scan = &held_scan_.place(*input.scan, T_memory_robot);
    scan_pipeline_.process(*scan, &diag.scan);
  }
  if (options.braking_limit && scan != nullptr) {
    const double a = config_.motion_limits.max_linear_accel_mps2;
    // The arcs the robot is on and is about to drive: the motion generator's state, and
    // this cycle's command before the speed cap. The robot turns from one to the other.
    const auto curvature_of = [&](const VelocityCommand& c) {
      return c.linear_mps > config_.motion_limits.deadband_linear_mps ? c.angular_radps / c.linear_mps : 0.0;
    };
    // What may be in the way: the scan's returns and, from the radio, the footprints of
    // fresh teammates, which a forward laser does not see beside the robot.
    obstacles_.points_robot_m = diag.scan.kept.points_robot_m;
    const Footprint footprint{options.footprint_length_m, options.footprint_width_m};
    // A teammate moves: its footprint is widened by the stop margin on every side and
    // stretched along its heading over the way it goes before it can have stopped: on at
    // its reported speed since the report and for a control period, then braking. Without
    // it, two robots closing head-on each braked as for a still obstacle while their gap
    // shrank at the sum of their speeds (harsh levels, 200 ms radio, seed 193).
    teammate_zones_.clear();
    for (RobotIndex k = 0; k < spec.robot_count(); ++k) {
      if (k == self_ || !is_fresh(input.team[k], input.now_s)) continue;
      const RobotState& mate = *input.team[k];
      const double speed_mps = mate.linear_velocity_mps;
      const double travel_m = speed_mps * (std::max(0.0, input.now_s - mate.stamp_s) + period_s) +
                              speed_mps * std::abs(speed_mps) / (2.0 * a);
      // And it is where the two estimates say only to within their errors: the margin
      // grows to k sigma of their difference once that is the larger. (Added to the
      // margin instead, the 4 cm of the default levels' 1 cm noise changed the paper
      // experiments' seed-1 runs enough that their shapes had not come back at the end.)
      const double widening_m =
          std::max(options.stop_margin_m, options.teammate_position_sigmas * std::hypot(input.own.position_sigma_m,
                                                                                        mate.position_sigma_m));
      const Footprint teammate_zone{footprint.length_m + 2.0 * widening_m + std::abs(travel_m),
                                    footprint.width_m + 2.0 * widening_m};
      const Pose2& T_world_teammate = mate.T_world_robot;
      const Pose2 T_world_zone{T_world_teammate.transform_point({0.5 * travel_m, 0.0}), T_world_teammate.heading_rad};
      const Pose2 T_robot_zone{T_world_robot.inverse_transform_point(T_world_zone.translation_m),
                               T_world_zone.heading_rad - T_world_robot.heading_rad};
      append_footprint_outline(T_robot_zone, teammate_zone, &obstacles_.points_robot_m);
      teammate_zones_.push_back({T_robot_zone, teammate_zone});
    }
    // Ground the scan no longer shows, beside and behind the robot, is taken from the
    // returns of the last return_memory_s. A return on a teammate's zone is not
    // remembered: the radio places the teammate, and where it was is not where it is.
    recent_returns_.append_unseen(*scan, T_memory_robot, input.now_s, &obstacles_.points_robot_m);
    static_returns_robot_m_.clear();
    for (const Eigen::Vector2d& p : diag.scan.kept.points_robot_m) {
      const bool on_teammate = std::any_of(teammate_zones_.begin(), teammate_zones_.end(), [&](const TeammateZone& zone) {
        return zone.footprint.covers(zone.T_robot_zone.inverse_transform_point(p));
      });
      if (!on_teammate) static_returns_robot_m_.push_back(p);
    }
    recent_returns_.record(static_returns_robot_m_, T_memory_robot, input.scan->stamp_s, input.now_s);
    diag.memory_in_odometry_frame = memory_frame_ == MemoryFrame::kOdometry;
    diag.remembered_returns = recent_returns_.size();
    // Turning in place swings the corners round: the yaw rate towards a point within
    // their reach is held to what stops short of it, as the forward speed is.
    const double alpha = config_.motion_limits.max_angular_accel_radps2;
    const double beyond_corners_m = diag.stall_relief ? kReliefTurnBeyondCorners_m : 0.0;
    diag.free_turn_left_rad = free_turn_angle_rad(obstacles_.points_robot_m, 1.0, footprint, kTurnHorizon_rad,
                                                  kTurnStep_rad, beyond_corners_m);
    diag.free_turn_right_rad = free_turn_angle_rad(obstacles_.points_robot_m, -1.0, footprint, kTurnHorizon_rad,
                                                   kTurnStep_rad, beyond_corners_m);
    // The turn goes on for a control period and, as the actuators lag the command, their
    // time constant, before it brakes.
    const double turn_on_s = period_s + options.actuator_time_constant_s;
    caps.max_left_radps = stopping_speed(std::max(0.0, diag.free_turn_left_rad - kTurnMargin_rad), alpha, turn_on_s);
    caps.max_right_radps =
        stopping_speed(std::max(0.0, diag.free_turn_right_rad - kTurnMargin_rad), alpha, turn_on_s);
    const auto speed_within = [&](double free_m) {
      return stopping_speed(std::max(0.0, free_m - options.stop_margin_m), a, period_s);
    };
    VelocityCommand next = motion_.preview(diag.total_robot_N, dt_s, caps).state;
    // A robot turns onto a new arc only if it can still stop on it: braking as hard as it
    // may, it is no slower than v - a dt next cycle. When the new arc is shorter than that
    // needs and the arc it is on is longer, it holds its arc: the yaw rate towards the new
    // one is capped to the present curvature at that speed (harsh levels, seeds 85 and
    // 211: a follower at 0.6 m/s turned towards a teammate its laser showed 0.7 m away,
    // and the new arc met it 0.2 m on).
    const double state_per_m = curvature_of(motion_.state());
    const double reachable_mps = std::max(0.0, motion_.state().linear_mps - a * dt_s);
    if (curvature_of(next) != state_per_m && reachable_mps > 0.0) {
      const double next_free_m =
          free_arc_length_m(obstacles_.points_robot_m, curvature_of(next), footprint, kBrakingHorizon_m, kArcStep_m);
      if (speed_within(next_free_m) < reachable_mps &&
          free_arc_length_m(obstacles_.points_robot_m, state_per_m, footprint, kBrakingHorizon_m, kArcStep_m) >
              next_free_m) {
        if (curvature_of(next) < state_per_m) {
          caps.max_right_radps = std::min(caps.max_right_radps, std::max(0.0, -state_per_m) * reachable_mps);
        } else {
          caps.max_left_radps = std::min(caps.max_left_radps, std::max(0.0, state_per_m) * reachable_mps);
        }
        next = motion_.preview(diag.total_robot_N, dt_s, caps).state;
      }
    }
    diag.free_distance_ahead_m = free_distance_ahead_m(obstacles_, {state_per_m, curvature_of(next)}, options);
    caps.max_forward_mps = speed_within(diag.free_distance_ahead_m);
    // A cap that slows the robot while its turn rate stays tightens its arc: the arc of the
    // slowed command is followed as well (three corridors, seed 802: braking towards a
    // corridor's exit, a follower turned ever tighter into the corridor's wall).
    // Only that arc is new: straight ahead and the other two arcs are counted already.
    if (caps.max_forward_mps < next.linear_mps) {
      const double slowed_per_m = curvature_of(motion_.preview(diag.total_robot_N, dt_s, caps).state);
      if (slowed_per_m != 0.0 && slowed_per_m != curvature_of(next) && slowed_per_m != curvature_of(motion_.state())) {
        diag.free_distance_ahead_m =
            std::min(diag.free_distance_ahead_m, free_arc_length_m(obstacles_.points_robot_m, slowed_per_m, footprint,
                                                                   kBrakingHorizon_m, kArcStep_m));
        caps.max_forward_mps = speed_within(diag.free_distance_ahead_m);
      }
    }
  }
  // A follower that stalled while giving way backs straight off over its own track, as
  // far as the track and what the braking limit knows of behind it (remembered returns,
  // teammates' zones) allow, stop margin off, slowing to stop within that room. A robot
  // that cannot reverse at all (max_reverse_mps 0) has no room.
  if (stall == StallResponse::kBackOff) {
    double room_m = 0.0;
    if (options.braking_limit && scan != nullptr && config_.motion_limits.max_reverse_mps > 0.0) {
      const Footprint footprint{options.footprint_length_m, options.footprint_width_m};
      const double reach_m = config_.controller.stall.back_off_distance_m;
      mirrored_robot_m_.clear();
      for (const Eigen::Vector2d& p : obstacles_.points_robot_m) mirrored_robot_m_.emplace_back(-p.x(), p.y());
      room_m = std::min(own_track_.free_distance_back_m(T_memory_robot, footprint, reach_m, kArcStep_m),
                        free_arc_length_m(mirrored_robot_m_, 0.0, footprint, reach_m + options.stop_margin_m,
                                          kArcStep_m) -
                            options.stop_margin_m);
    }
    if (room_m >= kArcStep_m) {
      const double a = config_.motion_limits.max_linear_accel_mps2;
      const double speed_mps = std::min({config_.controller.stall.back_off_speed_mps,
                                         config_.motion_limits.max_reverse_mps, stopping_speed(room_m, a, period_s)});
      diag.giving_way = giving_way;
      diag.stall_back_off = true;
      diag.back_off_room_m = room_m;
      diag.motion = motion_.back_up(speed_mps, dt_s);
      out->command = diag.motion.command;
      return;
    }
    stall_relief_.stop_back_off(input.now_s, T_world_robot.translation_m);
  }
  if (giving_way) {
    diag.giving_way = true;
    caps.max_forward_mps = std::min(caps.max_forward_mps, options.give_way_speed_mps);
  }
  diag.motion = motion_.advance(diag.total_robot_N, dt_s, caps);
  out->command = diag.motion.command;
}

}  // namespace formation
