#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/config/formation_config.h"
#include "formation/maps/occupancy_map.h"
#include "harness/sim/diff_drive_robot.h"
#include "harness/scenario/observation_spec.h"
#include "harness/sim/fault_model.h"
#include "harness/sim/odometry.h"
#include "harness/sim/radio.h"
#include "harness/sim/simulated_laser.h"
#include "harness/sim/walking_person.h"

namespace harness {

/// How the leader gets its goal force.
enum class LeaderPlanner { kPlannerReactor, kStraightLine };

/// Everything one run needs, parsed and validated from a scenario file (format:
/// harness/scenario/README.md). Past the loader, the runner trusts it.
struct Scenario {
  std::string name;
  std::string source;  ///< the scenario file
  /// Every file the scenario was read from: itself, its base, the formation config and the
  /// maps with their images. A sweep's identity is their content (harness/run/sweep_identity.h).
  std::vector<std::string> input_files;
  /// The world: the map the robots move in, and the leader's prior map (the same map
  /// unless the scenario names another, e.g. one without an obstacle that appears).
  formation::OccupancyMap world_map;
  formation::OccupancyMap leader_map;
  /// The formation, and every robot's model (formation.robot): what the controllers
  /// drive, the simulator moves and the verifier checks.
  formation::FormationConfig formation;
  /// The leader's start pose; the followers start in the rest shape around it.
  formation::Pose2 T_world_leader_start;
  Eigen::Vector2d goal_world_m = Eigen::Vector2d::Zero();
  LeaderPlanner leader_planner = LeaderPlanner::kPlannerReactor;
  std::uint64_t seed = 1;
  /// How long the run may take [s]; a scenario file that leaves it out gets time_budget()'s.
  double duration_s = 120.0;
  double physics_step_s = 0.01;
  /// The controllers' period in the run, replacing the formation config's [s].
  double control_period_s = 0.1;
  LaserModel laser;
  LocalisationModel localisation;
  OdometryModel odometry;
  RadioModel radio;
  std::vector<WalkingPerson> people;
  FaultModel faults;
  /// Check clearances and continuous collisions at every physics step.
  bool verify = true;
  /// Query every clearance, distance and continuous check at every step, skipping none a
  /// bound answers: slow, for confirming the bounded verification's verdict.
  bool verify_exhaustively = false;
  /// Keep what each controller perceived and decided every cycle (RunResult::robot_cycles,
  /// written as diagnostics.jsonl for the report's replay). Not a scenario key: `run` turns
  /// it on, sweeps leave it off. It never changes the trajectory.
  bool record_diagnostics = false;
  /// The paper's observations to check on the run, when the scenario names some.
  std::optional<ObservationSpec> observations;
};

}  // namespace harness
