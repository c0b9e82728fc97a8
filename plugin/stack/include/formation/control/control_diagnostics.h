#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "formation/control/leader_attraction.h"
#include "formation/environment/environment_force.h"
#include "formation/environment/scan_pipeline.h"
#include "formation/motion/motion_generator.h"
#include "formation/structure/spring_damper.h"

namespace formation {

/// Why a robot is braking instead of following its forces.
enum class SafeStopReason {
  kNone,
  kOwnStateInvalid,  ///< own pose or velocity not finite
  kNoScan,           ///< follower without a scan yet
  kScanStale,        ///< follower whose newest scan is older than scan_timeout_s
  kTeammateStale,    ///< a linked teammate is stale or missing (policy kBrake)
  kNoFreshLink,      ///< no linked teammate is fresh (policy kDropLinks)
  kPlannerStop,      ///< leader whose attraction source asked to stop (see requires_stop)
};

/// Short stable name of a reason, for logs and reports ("teammate_stale", ...).
const char* to_string(SafeStopReason reason);

/// Everything one control cycle computed, for plots, logs and tests. Forces in world
/// unless the name says robot frame.
struct ControlDiagnostics {
  double dt_s = 0.0;
  bool is_leader = false;
  SafeStopReason safe_stop = SafeStopReason::kNone;
  /// Robots whose state was stale or missing this cycle (their links were not used).
  std::vector<RobotIndex> stale_teammates;

  StructureForce structure;  ///< SD_i with each link's term
  Eigen::Vector2d damping_world_N = Eigen::Vector2d::Zero();      ///< D_i (followers)
  Eigen::Vector2d environment_world_N = Eigen::Vector2d::Zero();  ///< E_i (followers)
  EnvironmentForce environment;  ///< E_i in the robot frame, per segment
  ProcessedScan scan;            ///< points and segments the follower used
  Attraction attraction;         ///< G_L (leader)
  Eigen::Vector2d total_world_N = Eigen::Vector2d::Zero();  ///< F_i or F_L, saturated
  /// The force the governor and the motion generator act on, robot frame [N]: the total
  /// in the frame the command acts in, all sideways while turning round (TurnRound).
  Eigen::Vector2d total_robot_N = Eigen::Vector2d::Zero();
  bool total_saturated = false;
  /// Free distance ahead of the footprint that the braking-distance limit used [m]
  /// (+inf when no path ahead reaches a return, or the limit is off).
  double free_distance_ahead_m = std::numeric_limits<double>::infinity();
  /// How far the robot could turn in place to the left and to the right before its
  /// footprint touches a return or a teammate's footprint, as the turn-rate limit used
  /// [rad] (+inf when clear within a quarter turn, or the limit is off).
  double free_turn_left_rad = std::numeric_limits<double>::infinity();
  double free_turn_right_rad = std::numeric_limits<double>::infinity();
  /// The braking limit lowered the forward or the turn cap further, for the way the base
  /// still takes to rest behind its latency and lag (StoppingSweep).
  bool sweep_limited = false;
  /// Whether the braking limit's memory of returns was kept in the odometry frame this
  /// cycle (the input had a finite odometry pose) rather than the localisation's world
  /// frame, and how many returns it held after this cycle's scan.
  bool memory_in_odometry_frame = false;
  std::size_t remembered_returns = 0;
  /// A follower with the right of way was beside this one, so it held back (followers).
  bool giving_way = false;
  /// The follower was stalled and is relieved (StallRelief).
  bool stall_relief = false;
  /// The follower's force stayed behind it, and the whole force turns it round (TurnRound).
  bool turning_round = false;
  /// The follower stalled while giving way and backed off this cycle
  /// (StallResponse::kBackOff), with this much of its own track behind it free of
  /// anything the braking limit knows of, its stop margin taken off [m] (+inf when not
  /// backing off).
  bool stall_back_off = false;
  double back_off_room_m = std::numeric_limits<double>::infinity();
  /// The back-off's arc [1/m] (robot frame, as OwnTrack's; 0: straight back, or none).
  double back_off_curvature_per_m = 0.0;
  MotionStep motion;

  /// Clears every field for a new cycle over `dt_s` [s], keeping the storage; the one
  /// place the cycle's diagnostics are reset.
  void reset(double cycle_dt_s, bool leader, std::size_t returns_remembered);
};

}  // namespace formation
