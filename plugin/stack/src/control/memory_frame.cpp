#include "formation/control/memory_frame.h"

#include <algorithm>
#include <cmath>

#include "formation/common/angle.h"

namespace formation {
namespace {

// How far beyond what the robot can drive between two updates its pose in the frame may
// move before it counts as a jump [m, rad].
constexpr double kJump_m = 0.25;
constexpr double kJump_rad = 20.0 * M_PI / 180.0;

}  // namespace

MemoryFrame::Update MemoryFrame::update(const ControlInput& input, const MotionLimits& limits) {
  const bool has_odometry = input.T_odom_robot.has_value() && input.T_odom_robot->is_finite();
  const Source source = has_odometry ? Source::kOdometry : Source::kWorld;
  Update result;
  result.T_memory_robot = has_odometry ? *input.T_odom_robot : input.own.T_world_robot;
  result.stamp_s = has_odometry ? input.odometry_stamp_s.value_or(input.now_s) : input.own.stamp_s;
  result.odometry = has_odometry;
  result.forget = source != source_;
  if (!result.forget) {
    const double elapsed_s = std::max(0.0, input.now_s - last_s_);
    const double reach_m = limits.max_forward_mps * elapsed_s + kJump_m;
    const double turn_rad = limits.max_angular_radps * elapsed_s + kJump_rad;
    const Pose2& now = result.T_memory_robot;
    result.forget = (now.translation_m - T_memory_robot_last_.translation_m).norm() > reach_m ||
                    std::abs(wrap_angle(now.heading_rad - T_memory_robot_last_.heading_rad)) > turn_rad;
  }
  source_ = source;
  T_memory_robot_last_ = result.T_memory_robot;
  last_s_ = input.now_s;
  return result;
}

}  // namespace formation
