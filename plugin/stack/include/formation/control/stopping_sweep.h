#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"
#include "formation/robot/robot_model.h"

namespace formation {

/// The way the robot's footprint sweeps until it is at rest, when its base is sent one
/// command now: the base answers the previous command until this one takes over, at once
/// or after the command's whole latency, then this command until the latency after its
/// hold, then a stop at the acceleration limits, each through the actuators' lag from the
/// velocity the robot has now (follow_command). The braking
/// limit's arcs take a command's curvature as given at once; the base's lag carries a turn
/// on the spot into the drive after it, along a tighter path than any of those arcs.
class StoppingSweep {
 public:
  /// Footprint points move at most this far between two poses looked at [m].
  static constexpr double kStep_m = 0.01;

  explicit StoppingSweep(const RobotModel& robot) : robot_(robot) {}

  /// Whether the footprint stays at least `margin_m` [m] (>= 0) off every point of
  /// `points_robot_m` (robot frame now, m) on the way, each side's distance measured
  /// along the footprint's axes. A point closer than the margin already counts from the
  /// clearance it has now, less a millimetre (the way may not come closer), and a point
  /// under the footprint already leaves the answer to the other limits: true.
  /// `velocity` is the base's velocity now and `previous` the command it follows until
  /// `command` takes over, at 0 or at `latency_s` [s] (>= 0): both are checked. `command`
  /// then holds until `latency_s` + `hold_s` [s] (`hold_s` > 0).
  bool clear(const std::vector<Eigen::Vector2d>& points_robot_m, const VelocityCommand& velocity,
             const VelocityCommand& previous, const VelocityCommand& command, double latency_s, double hold_s,
             double margin_m) const;

 private:
  // One way: `previous` until `takes_over_s`, `command` until `stop_from_s`, then the stop;
  // clear when no point comes within `keep_m` [m] of the footprint.
  bool way_clear(const std::vector<Eigen::Vector2d>& points_robot_m, const VelocityCommand& velocity,
                 const VelocityCommand& previous, const VelocityCommand& command, double takes_over_s,
                 double stop_from_s, double keep_m) const;

  RobotModel robot_;
  // way_clear's storage, reused from call to call: the way's poses, the points near it.
  mutable std::vector<Pose2> way_;
  mutable std::vector<Eigen::Vector2d> near_;
};

}  // namespace formation
