#include "formation/control/held_scan.h"

namespace formation {

const LaserScan& HeldScan::place(const LaserScan& scan, const Pose2& T_frame_robot) {
  // A NaN stamp equals no stamp: every such scan counts as new and is left as it is.
  if (!has_first_pose_ || !(scan.stamp_s == stamp_s_)) {
    has_first_pose_ = true;
    stamp_s_ = scan.stamp_s;
    T_frame_robot_first_ = T_frame_robot;
    last_was_held_ = false;
    return scan;
  }
  const Pose2 T_robot_now_robot_then{T_frame_robot.inverse_transform_point(T_frame_robot_first_.translation_m),
                                     T_frame_robot_first_.heading_rad - T_frame_robot.heading_rad};
  last_was_held_ = true;
  placed_ = scan;
  placed_.T_robot_sensor = T_robot_now_robot_then.compose(scan.T_robot_sensor);
  return placed_;
}

}  // namespace formation
