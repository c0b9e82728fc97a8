#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "formation/config/formation_config.h"
#include "formation/driver/cfg_source.h"
#include "formation/maps/occupancy_map.h"

namespace formation::driver {

/// A goal in the world frame: position [m] and heading [rad] (the heading is kept for
/// Player's planner interface; the formation drives to the position).
struct GoalPose {
  Eigen::Vector2d position_world_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
};

/// Everything one `formation` driver block configures, parsed and validated. The options
/// and their defaults are documented in plugin/driver/README.md.
struct DriverOptions {
  /// This robot's name and index in the formation.
  std::string robot_name;
  RobotIndex self = 0;
  bool is_leader = false;
  /// The formation config (`config` file), with the block's overrides applied.
  FormationConfig formation;
  /// The leader's prior map for its planner (`map`), when given; without it the leader
  /// uses the straight-line attraction.
  std::optional<OccupancyMap> leader_map;
  /// Optional goal at start-up (`goal [x y yaw]`, m m deg).
  std::optional<GoalPose> initial_goal;
  /// Whether the pose the "output" position2d reports is the robot's odometry (`odometry
  /// output`, the default: Player's drivers of a robot's base, p2os or Stage's position2d,
  /// report their dead-reckoned pose there) or the robot has none to offer (`odometry
  /// none`: an output device that reports no pose). With odometry the braking limit keeps
  /// its memory of returns in the odometry frame (ControlInput::T_odom_robot).
  bool odometry_from_output = true;
};

/// Reads and checks the options of a driver block. Throws formation::ConfigError naming
/// the block, the option and the value when a required option is missing, a value is
/// malformed or out of range, the role contradicts the formation config, the robot is
/// not in it, or a leader-only option is given to a follower. (Player itself warns about
/// options that no driver reads.)
DriverOptions parse_driver_options(const CfgSource& cfg);

}  // namespace formation::driver
