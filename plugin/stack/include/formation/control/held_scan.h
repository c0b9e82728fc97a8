#pragma once

#include <optional>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"

namespace formation {

/// A scan placed where its returns are now: one given again (to the controller, to the
/// leader's planner), and one that arrives late, after the robot has moved on.
///
/// A robot that misses a scan goes on with the last one it received (the harness's lost
/// scans; a Player laser that skips a cycle). Its readings were taken from where the robot
/// was then: used as they are, every wall stays where it was relative to the robot while
/// the robot drives on. And a scan that comes a cycle late (a busy computer, a cycle that
/// did not run) was taken from where the robot was at its stamp, not where it is.
///
/// The robot's stamped poses in a fixed frame (its odometry when it has one, else its
/// localisation's world frame) are kept for a short while. A scan is told apart by its
/// stamp; when first given, its pose is the robot's pose at its stamp, interpolated
/// between the kept poses (the oldest kept when the scan is older than them all, the pose
/// given when it is no older than that). A copy is returned whose sensor pose
/// (LaserScan::T_robot_sensor) is the sensor's pose then, in the robot's frame now, so that
/// every reading lands where it was seen; a scan no older than the pose is returned as it
/// is. Deterministic.
class HeldScan {
 public:
  /// The scan to use this cycle, the robot at `T_frame_robot` in the fixed frame (m, rad)
  /// as measured at `pose_stamp_s` (the clock of the scans' stamps) [s]. The reference
  /// stays valid until the next call.
  /// `velocity`, when given, is the robot's forward speed [m/s] and yaw rate [rad/s] at
  /// that stamp: between two poses that both have one, the pose at a stamp follows the
  /// cubic whose ends have those rates (a turn that reverses between two cycles is not a
  /// straight blend of their headings); otherwise the blend is linear.
  const LaserScan& place(const LaserScan& scan, const Pose2& T_frame_robot, double pose_stamp_s,
                         const std::optional<VelocityCommand>& velocity = std::nullopt);

  /// Forgets the kept poses: the fixed frame changed or jumped (an odometry reset, a
  /// relocalisation). The next scan given, even a held one, is placed from the pose of
  /// that cycle.
  void forget();

  /// Whether the last place() returned a scan given before (since the last forget()): its
  /// readings are counted already wherever they are accumulated (an obstacle map's
  /// evidence) and must not be counted again. A late scan given for the first time is new.
  bool last_was_held() const { return last_was_held_; }

 private:
  struct StampedPose {
    double stamp_s;
    Pose2 T_frame_robot;
    std::optional<VelocityCommand> velocity;
  };
  // The robot's pose at `stamp_s` from the kept poses (the newest is this cycle's).
  Pose2 pose_at(double stamp_s) const;
  // The pose a fraction `f` of the way from `a` to `b`, both with velocities.
  static Pose2 hermite(const StampedPose& a, const StampedPose& b, double f);

  std::vector<StampedPose> track_;  // oldest first, stamps increasing
  bool has_scan_pose_ = false;
  bool last_was_held_ = false;
  double stamp_s_ = 0.0;
  Pose2 T_frame_robot_at_scan_;
  LaserScan placed_;
};

}  // namespace formation
