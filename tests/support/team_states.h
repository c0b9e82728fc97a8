#pragma once

#include <optional>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/common/robot_state.h"
#include "formation/control/control_input.h"
#include "formation/control/control_cycle_config.h"

namespace formation::testing {

/// The team at its rest shape round a leader at T_world_leader, every state stamped `now_s`.
inline std::vector<std::optional<RobotState>> team_at_rest(const ControlCycleConfig& config, const Pose2& T_world_leader,
                                                           double now_s) {
  std::vector<std::optional<RobotState>> team;
  for (const Eigen::Vector2d& offset : config.shape_offsets_leader_m) {
    RobotState state;
    state.T_world_robot = Pose2{T_world_leader.transform_point(offset), T_world_leader.heading_rad};
    state.stamp_s = now_s;
    team.push_back(state);
  }
  return team;
}

/// Robot `self`'s input at `now_s`: its own state from `team`, the scan, the whole team.
inline ControlInput input_for(RobotIndex self, const std::vector<std::optional<RobotState>>& team, const LaserScan* scan,
                              double now_s) {
  ControlInput input;
  input.now_s = now_s;
  input.own = *team[self];
  input.scan = scan;
  input.team = team;
  return input;
}

}  // namespace formation::testing
