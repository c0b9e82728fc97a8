#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"
#include "formation/control/control_diagnostics.h"
#include "formation/control/leader_attraction.h"

namespace harness {

/// One robot at one control cycle (or where a run stopped), as trajectory.csv records it.
struct TrajectorySample {
  double time_s = 0.0;
  std::size_t robot = 0;
  formation::Pose2 pose;                  ///< true pose, world
  formation::VelocityCommand commanded;   ///< what its controller sent
  formation::VelocityCommand actual;      ///< its true velocity
  double clearance_m = 0.0;               ///< footprint to the nearest wall
  /// Magnitude of the total force its controller applied, saturated [N].
  double force_N = 0.0;
  /// Its command was held at zero by the dead band this cycle.
  bool in_deadband = false;
};

/// The whole team at one control cycle.
struct CycleSample {
  double time_s = 0.0;
  /// RMS over the robots of each one's distance to its place in the rest shape around
  /// the leader's true pose [m] (0 for the leader itself).
  double formation_error_m = 0.0;
};

/// The leader's global plan as its planner held it after a (re)plan: the first plan, and
/// one record each time the replan count grew.
struct PlanRecord {
  double time_s = 0.0;
  std::size_t replans = 0;                        ///< the count after this plan
  std::vector<Eigen::Vector2d> global_path_world_m;  ///< E*'s path, world [m]
};

/// What one robot's controller perceived and decided at a control cycle it ran, as the
/// report's replay shows it (diagnostics.jsonl). Kept only when the scenario asks
/// (Scenario::record_diagnostics). Points and segments in the robot frame, forces in world.
struct RobotCycleRecord {
  double time_s = 0.0;
  std::size_t robot = 0;
  formation::SafeStopReason safe_stop = formation::SafeStopReason::kNone;
  bool giving_way = false;
  bool stall_relief = false;
  bool turning_round = false;
  Eigen::Vector2d structure_world_N = Eigen::Vector2d::Zero();    ///< SD_i
  Eigen::Vector2d environment_world_N = Eigen::Vector2d::Zero();  ///< E_i (followers)
  Eigen::Vector2d attraction_world_N = Eigen::Vector2d::Zero();   ///< G_L (the leader)
  Eigen::Vector2d total_world_N = Eigen::Vector2d::Zero();        ///< F_i or F_L, saturated
  /// What the braking limit saw (ControlDiagnostics): the free way ahead [m] and how far
  /// the robot could turn on the spot to the left and right [rad], +inf when unbounded.
  double free_distance_ahead_m = 0.0;
  double free_turn_left_rad = 0.0;
  double free_turn_right_rad = 0.0;
  /// The stopping sweep lowered the forward cap (ControlDiagnostics::sweep_limited).
  bool sweep_limited = false;
  /// The scan's returns inside the security distance that the controller kept [m].
  std::vector<Eigen::Vector2d> returns_robot_m;
  /// The segments fitted to them [m].
  std::vector<formation::LineSegment> segments_robot_m;
};

/// Where the walking people were at a control cycle (kept with RobotCycleRecord).
struct PeopleSample {
  double time_s = 0.0;
  std::vector<Eigen::Vector2d> positions_world_m;
};

/// Figures of one robot over a run.
struct RobotFigures {
  std::string name;
  double path_length_m = 0.0;
  double max_v_mps = 0.0;
  double max_w_radps = 0.0;
  double min_clearance_m = 0.0;
};

/// How a run ended: at the goal, collision-free (success); stopped safely because the
/// leader's planner said it could not go on, and why (graceful stop: leader_status); out
/// of time; or in a collision (verified runs only).
enum class RunOutcome { kSuccess, kGracefulStop, kTimeout, kCollision };

/// The verdict and figures of one run (metrics.json). Wall-clock fields are the only
/// ones that differ between two runs of the same scenario and seed.
struct RunResult {
  std::string scenario;
  /// The scenario file, absolute, so `formation-harness verify` can find the map again.
  std::string scenario_file;
  /// The world map's image and placement, for reports that draw it.
  std::string map_image;
  double map_resolution_m = 0.0;
  Eigen::Vector2d map_origin_m = Eigen::Vector2d::Zero();
  std::uint64_t seed = 0;
  /// False when the run was made without verification: collision_free then claims nothing.
  bool verified = true;
  /// True when verified with every query at every step (MotionVerifier::kExhaustive).
  bool verified_exhaustively = false;
  bool collision_free = true;
  bool goal_reached = false;
  RunOutcome outcome = RunOutcome::kTimeout;
  double time_to_goal_s = -1.0;  ///< -1 when not reached
  formation::AttractionStatus leader_status = formation::AttractionStatus::kNoGoal;
  /// When the leader's planner gave up (goal unreachable, stuck): where its way is
  /// narrowest, or the region walled off (metrics.json "planner_blockage").
  std::optional<formation::PlanBlockage> leader_blockage;
  /// Closest approach of any footprint to a wall or person [m], and where and when.
  double min_clearance_m = 0.0;
  Eigen::Vector2d min_clearance_where_m = Eigen::Vector2d::Zero();
  double min_clearance_time_s = 0.0;
  std::string min_clearance_robot;
  double min_inter_robot_distance_m = 0.0;
  /// The first collision, when there was one: what touched, where (the robot's centre, or
  /// the middle between two robots) and when.
  std::string collision_description;
  Eigen::Vector2d collision_where_m = Eigen::Vector2d::Zero();
  double collision_time_s = 0.0;
  double formation_error_rms_m = 0.0;
  double formation_error_final_m = 0.0;
  std::vector<RobotFigures> robots;
  std::size_t control_cycles = 0;
  std::size_t physics_steps = 0;
  std::size_t replans = 0;
  double sim_time_s = 0.0;
  // Wall clock:
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  double max_control_cycle_compute_s = 0.0;
  std::vector<TrajectorySample> trajectory;
  std::vector<CycleSample> cycles;
  std::vector<PlanRecord> plans;
  /// Per robot and control cycle it ran, in time order; empty unless recorded.
  std::vector<RobotCycleRecord> robot_cycles;
  /// Per control cycle, when the scenario has people and diagnostics are recorded.
  std::vector<PeopleSample> people;
};

}  // namespace harness
