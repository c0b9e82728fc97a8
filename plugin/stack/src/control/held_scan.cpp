#include "formation/control/held_scan.h"

#include <cmath>

#include "formation/common/angle.h"

namespace formation {
namespace {

// Poses are kept this long [s]: beyond any scan the input checks still let through.
constexpr double kTrackSpan_s = 2.0;

}  // namespace

void HeldScan::forget() {
  has_scan_pose_ = false;
  track_.clear();
}

Pose2 HeldScan::hermite(const StampedPose& a, const StampedPose& b, double f) {
  // Cubic Hermite basis at f in [0, 1]: the ends' values (h00, h01) and rates (h10, h11).
  const double f2 = f * f, f3 = f2 * f;
  const double h01 = -2.0 * f3 + 3.0 * f2, h00 = 1.0 - h01, h10 = f3 - 2.0 * f2 + f, h11 = f3 - f2;
  const double dt_s = b.stamp_s - a.stamp_s;
  const double heading_a = a.T_frame_robot.heading_rad;
  const double turned_rad = wrap_angle(b.T_frame_robot.heading_rad - heading_a);
  const Eigen::Vector2d va = a.velocity->linear_mps * a.T_frame_robot.x_axis();
  const Eigen::Vector2d vb = b.velocity->linear_mps * b.T_frame_robot.x_axis();
  return Pose2{h00 * a.T_frame_robot.translation_m + h01 * b.T_frame_robot.translation_m + dt_s * (h10 * va + h11 * vb),
               heading_a + h01 * turned_rad + dt_s * (h10 * a.velocity->angular_radps + h11 * b.velocity->angular_radps)};
}

Pose2 HeldScan::pose_at(double stamp_s) const {
  if (stamp_s <= track_.front().stamp_s) return track_.front().T_frame_robot;
  for (std::size_t k = 1; k < track_.size(); ++k) {
    const StampedPose& a = track_[k - 1];
    const StampedPose& b = track_[k];
    if (stamp_s > b.stamp_s) continue;
    const double f = (stamp_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
    if (a.velocity && b.velocity) return hermite(a, b, f);
    return Pose2{a.T_frame_robot.translation_m + f * (b.T_frame_robot.translation_m - a.T_frame_robot.translation_m),
                 a.T_frame_robot.heading_rad + f * wrap_angle(b.T_frame_robot.heading_rad - a.T_frame_robot.heading_rad)};
  }
  return track_.back().T_frame_robot;
}

const LaserScan& HeldScan::place(const LaserScan& scan, const Pose2& T_frame_robot, double pose_stamp_s,
                                 const std::optional<VelocityCommand>& velocity) {
  // The track: poses in stamp order, a repeated stamp replacing its pose, the old let go.
  if (std::isfinite(pose_stamp_s)) {
    if (!track_.empty() && pose_stamp_s == track_.back().stamp_s) track_.pop_back();
    if (track_.empty() || pose_stamp_s > track_.back().stamp_s) track_.push_back({pose_stamp_s, T_frame_robot, velocity});
    while (track_.size() > 2 && track_.front().stamp_s < pose_stamp_s - kTrackSpan_s) track_.erase(track_.begin());
  }
  // A NaN stamp equals no stamp: every such scan counts as new and is left as it is.
  if (!has_scan_pose_ || !(scan.stamp_s == stamp_s_)) {
    has_scan_pose_ = true;
    stamp_s_ = scan.stamp_s;
    last_was_held_ = false;
    const bool late = !track_.empty() && std::isfinite(pose_stamp_s) && scan.stamp_s < pose_stamp_s;
    T_frame_robot_at_scan_ = late ? pose_at(scan.stamp_s) : T_frame_robot;
    if (!late) return scan;
  } else {
    last_was_held_ = true;
  }
  const Pose2 T_robot_now_robot_then{T_frame_robot.inverse_transform_point(T_frame_robot_at_scan_.translation_m),
                                     T_frame_robot_at_scan_.heading_rad - T_frame_robot.heading_rad};
  placed_ = scan;
  placed_.T_robot_sensor = T_robot_now_robot_then.compose(scan.T_robot_sensor);
  return placed_;
}

}  // namespace formation
