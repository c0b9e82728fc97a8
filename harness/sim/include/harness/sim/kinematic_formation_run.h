#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "formation/config/formation_config.h"
#include "formation/control/robot_cycle.h"
#include "formation/control/straight_line_attraction.h"
#include "harness/sim/segment_world.h"

namespace harness {

/// A formation driven by the stack's controllers on exact unicycle kinematics in a
/// segment world: every robot applies its command exactly, sees noise-free scans, and
/// receives every teammate's state of the same cycle. The ideal loop, for the controller
/// demo and the stack's closed-loop tests; the experiment harness adds dynamics, noise and
/// radio on top of the same controllers.
class KinematicFormationRun {
 public:
  /// Places the formation in its rest shape with the leader at `T_world_leader`; the
  /// leader drives towards `goal_world_m` with `attraction` (by default a straight-line
  /// attraction built from the config).
  KinematicFormationRun(const formation::FormationConfig& config, SegmentWorld world,
                        const LaserSpec& laser, const formation::Pose2& T_world_leader,
                        const Eigen::Vector2d& goal_world_m,
                        std::unique_ptr<formation::LeaderAttraction> attraction = nullptr);

  /// Runs one control period for every robot (in index order) and integrates the motion.
  void step();

  double now_s() const { return now_s_; }
  const std::vector<formation::RobotState>& states() const { return states_; }
  const formation::ControlOutput& last_output(formation::RobotIndex robot) const { return cycles_[robot].output(); }
  formation::AttractionStatus leader_status() const { return leader().attraction_status(); }
  const SegmentWorld& world() const { return world_; }
  const formation::LeaderAttraction& attraction() const { return *leader().attraction(); }

  /// RMS over robots of the distance between each robot and where the rest shape, placed
  /// at the leader's current pose, puts it [m].
  double formation_error_m() const;

 private:
  formation::FormationConfig config_;
  SegmentWorld world_;
  LaserSpec laser_;
  const formation::RobotCycle& leader() const { return cycles_[config_.formation.leader]; }

  std::vector<formation::RobotCycle> cycles_;
  std::vector<formation::RobotState> states_;
  formation::ControlInput input_;
  double now_s_ = 0.0;
};

}  // namespace harness
