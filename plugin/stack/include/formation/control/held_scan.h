#pragma once

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"

namespace formation {

/// A scan given again (to the controller, to the leader's planner), placed where its
/// returns are now.
///
/// A robot that misses a scan goes on with the last one it received (the harness's lost
/// scans; a Player laser that skips a cycle). Its readings were taken from where the robot
/// was then: used as they are, every wall stays where it was relative to the robot while
/// the robot drives on. At the harsh levels, default experiment, seed 273 (with the
/// reverted push-only-across variant), five scans were lost in a row; the right follower
/// drove 0.35 m on a scan that showed the wall 0.6 to 0.9 m ahead, and when a scan came
/// again the wall was 0.3 m off at 0.7 m/s: too close to stop.
///
/// A scan is told apart by its stamp. The robot's pose in a fixed frame (its odometry when
/// it has one, else its localisation's world frame) is remembered on the cycle a scan is
/// first given; when the same scan is given again, a copy is returned whose sensor pose
/// (LaserScan::T_robot_sensor) is the sensor's pose then, in the robot's frame now, so that
/// every reading lands where it was seen. The pose of the first cycle stands in for the
/// pose at the stamp: off by what the robot drives between the scan and the cycle.
/// Deterministic; a new scan is returned as it is, untouched.
class HeldScan {
 public:
  /// The scan to use this cycle, the robot at `T_frame_robot` in the fixed frame (m, rad).
  /// `scan` itself when its stamp differs from the last one given (a new scan; the pose is
  /// remembered as its own), else the held copy with its sensor moved by
  /// T_robot_now_robot_then = T_frame_robot^-1 * T_frame_robot_then. The reference stays
  /// valid until the next call.
  const LaserScan& place(const LaserScan& scan, const Pose2& T_frame_robot);

  /// Forgets the pose a scan was first given at: the fixed frame changed or jumped (an
  /// odometry reset, a relocalisation). The next scan given, even a held one, is placed
  /// from the pose of that cycle.
  void forget() { has_first_pose_ = false; }

  /// Whether the last place() returned a placed copy: its scan had been given before (since
  /// the last forget()), so its readings are counted already wherever they are
  /// accumulated (an obstacle map's evidence) and must not be counted again.
  bool last_was_held() const { return last_was_held_; }

 private:
  bool has_first_pose_ = false;
  bool last_was_held_ = false;
  double stamp_s_ = 0.0;
  Pose2 T_frame_robot_first_;
  LaserScan placed_;
};

}  // namespace formation
