#pragma once

#include <optional>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/robot_state.h"
#include "formation/common/velocity_command.h"
#include "formation/control/control_diagnostics.h"
#include "formation/control/leader_attraction.h"

namespace formation {

/// The inputs of one control cycle of one robot.
struct ControlInput {
  /// Time of this cycle on the formation's common clock [s].
  double now_s = 0.0;
  /// The robot's own state (world frame), from its localisation.
  RobotState own;
  /// The robot's pose in its odometry frame (the fixed frame of its own dead reckoning,
  /// m and rad: smooth from cycle to cycle, drifting over a run), or nullopt when it has
  /// none. When given and finite, the safety governor's memory of returns is kept in this
  /// frame (MemoryFrame), so that the localisation's noise does not move the walls it
  /// remembers from one cycle to the next; otherwise in the world frame of `own`.
  std::optional<Pose2> T_odom_robot;
  /// When T_odom_robot was measured, on the clock of the scans' stamps [s]; nullopt: at
  /// now_s. A scan older than the pose it is used with is placed at the pose of its stamp.
  std::optional<double> odometry_stamp_s;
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

}  // namespace formation
