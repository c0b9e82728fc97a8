#pragma once

#include <initializer_list>
#include <optional>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/robot_state.h"
#include "formation/common/velocity_command.h"
#include "formation/config/formation_config.h"
#include "formation/control/control_diagnostics.h"
#include "formation/control/free_arc.h"
#include "formation/control/held_scan.h"
#include "formation/control/own_track.h"
#include "formation/control/recent_returns.h"
#include "formation/control/stall_relief.h"
#include "formation/environment/scan_pipeline.h"
#include "formation/motion/motion_generator.h"

namespace formation {

/// The inputs of one control cycle of one robot.
struct ControlInput {
  /// Time of this cycle on the formation's common clock [s].
  double now_s = 0.0;
  /// The robot's own state (world frame), from its localisation.
  RobotState own;
  /// The robot's pose in its odometry frame (the fixed frame of its own dead reckoning,
  /// m and rad: smooth from cycle to cycle, drifting over a run), or nullopt when it has
  /// none. When given and finite, the braking limit's memory of returns (RecentReturns) is
  /// kept in this frame, so that the localisation's noise does not move the walls it
  /// remembers from one cycle to the next; otherwise in the world frame of `own`.
  std::optional<Pose2> T_odom_robot;
  /// The robot's newest laser scan, or null when none has arrived yet.
  const LaserScan* scan = nullptr;
  /// team[k]: the last state received from robot k (its own stamp says how old it is), or
  /// nullopt when nothing was received. Size = number of robots; the robot's own slot is
  /// ignored (`own` is used).
  std::vector<std::optional<RobotState>> team;
  /// G_L (leader only): the goal force from the leader's attraction source, world [N].
  Attraction attraction;
};

/// The result of one control cycle.
struct ControlOutput {
  VelocityCommand command;
  ControlDiagnostics diagnostics;
};

/// One robot's control cycle (paper, sections III-V and Fig. 1). The same object runs in
/// the harness and in the Player driver.
///
/// Follower: F_i = SD_i + D_i + E_i (eq. 5), E_i from the laser scan through the scan
/// pipeline. Leader: F_L = G_L + SD_L (eq. 6). The total is saturated, rotated into the
/// robot frame and handed to the motion generator, whose command is the output.
///
/// Safe behaviour (documented choice): when the leader's attraction source reports a
/// status that requires_stop() (goal unreachable, stuck, no scan, ...), when the robot's
/// own state is not finite, when a
/// follower has no scan younger than scan_timeout_s, or when a linked teammate's state is
/// older than teammate_timeout_s (policy kBrake; under kDropLinks only when no linked
/// teammate is fresh), the robot brakes to a stop at its acceleration limits and reports
/// the reason. It resumes by itself once the data are fresh again. With
/// AngleReference::kLeaderHeading a follower's torsional links also need the leader's
/// heading, so for a follower with torsional links a stale leader counts as a stale
/// teammate even when the two are not linked.
/// How far the robot can drive forward before its footprint (ControllerOptions) touches one
/// of `points` (robot frame) [m]: the smallest of the distance straight ahead and those
/// along the arcs of `curvatures_per_m` (1/m, positive turning left; 0 adds nothing to
/// straight ahead), each as free_arc_length_m computes it up to 1.5 m in 0.02 m steps;
/// +inf when no path reaches a point, 0 when one is under the footprint already. The
/// braking-distance limit's input: a robot turning towards a wall closes on it faster
/// than the distance straight ahead shows.
double free_distance_ahead_m(const ScanPoints& points, std::initializer_list<double> curvatures_per_m,
                             const ControllerOptions& options);

/// Whether `scan` is recent enough to act on at `now_s` [s, the formation's common clock]:
/// its stamp is finite and within options.scan_timeout_s of now, either way (a stamp from
/// the future beyond the timeout means the clocks disagree). A follower brakes on a scan
/// that is not (SafeStopReason::kScanStale); a leader is given none instead
/// (leader_scan_if_fresh).
bool scan_is_fresh(const LaserScan& scan, double now_s, const ControllerOptions& options);

/// The scan a leader's caller hands the leader's attraction source and controller at
/// `now_s` [s]: `scan` while it is fresh (scan_is_fresh), else null, so that the planner
/// asks to stop (AttractionStatus::kNoScan). The Player driver and the harness both go by
/// it, so a leader whose laser has gone quiet behaves the same in each.
const LaserScan* leader_scan_if_fresh(const LaserScan* scan, double now_s, const ControllerOptions& options);

class FormationController {
 public:
  /// `config` must come from the config loader (validated); `self` < robot count.
  FormationController(const FormationConfig& config, RobotIndex self);

  /// Runs one cycle. `out` is overwritten; its storage is reused across cycles.
  void step(const ControlInput& input, ControlOutput* out);

  RobotIndex self() const { return self_; }
  bool is_leader() const { return self_ == config_.formation.leader; }
  const MotionGenerator& motion_generator() const { return motion_; }

 private:
  bool is_fresh(const std::optional<RobotState>& state, double now_s) const;
  // Whether a fresh follower listed before this one is beside it (ControllerOptions::give_way).
  bool gives_way(const ControlInput& input, const Pose2& T_world_robot) const;
  void brake(SafeStopReason reason, ControlOutput* out);
  // The robot's pose in the frame of the memory of returns this cycle, which is its
  // odometry's when given, else the world; on a change or jump of that frame, forgets
  // the memory and the held scan's first pose.
  Pose2 track_memory_frame(const ControlInput& input);

  FormationConfig config_;
  RobotIndex self_;
  ScanPipeline scan_pipeline_;
  // A teammate's zone in the braking limit: the footprint at T_robot_zone (robot frame).
  struct TeammateZone {
    Pose2 T_robot_zone;
    Footprint footprint;
  };

  ScanPoints obstacles_;  // the braking limit's points, storage reused across cycles
  std::vector<TeammateZone> teammate_zones_;             // this cycle's, storage reused
  std::vector<Eigen::Vector2d> static_returns_robot_m_;  // the scan's returns off those zones
  std::vector<Eigen::Vector2d> mirrored_robot_m_;  // the braking limit's points, x reversed, for backing off
  MotionGenerator motion_;
  RecentReturns recent_returns_;
  OwnTrack own_track_;  // in the memory's frame, as recent_returns_
  HeldScan held_scan_;
  // The frame the memory's returns are in, and the robot's pose in it when last used.
  enum class MemoryFrame { kNone, kOdometry, kWorld };
  MemoryFrame memory_frame_ = MemoryFrame::kNone;
  Pose2 T_memory_robot_last_;
  double memory_pose_last_s_ = 0.0;
  std::optional<double> last_cycle_s_;
  bool has_torsional_link_ = false;
  std::vector<std::optional<LinkEndpoint>> endpoints_;
  std::vector<bool> linked_;  // linked_[k]: a link joins this robot and robot k
  StallRelief stall_relief_;
  EnvironmentForceOptions environment_options_;  // the config's, with this cycle's relief
};

}  // namespace formation
