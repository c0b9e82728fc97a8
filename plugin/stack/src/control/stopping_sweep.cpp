#include "formation/control/stopping_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formation/common/pose2.h"
#include "formation/robot/base_response.h"

namespace formation {
namespace {

// The base is taken to be at rest below these speeds, and the way to end here at the latest.
constexpr double kRestLinear_mps = 1e-3;
constexpr double kRestAngular_radps = 1e-3;
constexpr double kLongestWay_s = 10.0;
constexpr double kShortestStep_s = 0.002;
constexpr double kLongestStep_s = 0.05;

// The footprint's box distance to a point in its frame: how far the box must grow on
// every side to cover it (negative under it).
double box_distance_m(const Footprint& footprint, const Eigen::Vector2d& p) {
  return std::max(std::abs(p.x()) - 0.5 * footprint.length_m, std::abs(p.y()) - 0.5 * footprint.width_m);
}

// The stop's target: the command's components come down to rest at the acceleration limits.
double towards_rest(double value, double decrease) {
  return value > 0.0 ? std::max(0.0, value - decrease) : std::min(0.0, value + decrease);
}

}  // namespace

bool StoppingSweep::clear(const std::vector<Eigen::Vector2d>& points_robot_m, const VelocityCommand& velocity,
                          const VelocityCommand& previous, const VelocityCommand& command, double latency_s,
                          double hold_s, double margin_m) const {
  double now_m = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : points_robot_m) now_m = std::min(now_m, box_distance_m(robot_.footprint, p));
  if (now_m <= 0.0) return true;
  const double keep_m = std::min(margin_m, now_m - 1e-3);
  // The command may take over at once or after the whole latency; either way it is
  // replaced no earlier than the latency after the hold.
  return way_clear(points_robot_m, velocity, previous, command, latency_s, latency_s + hold_s, keep_m) &&
         (latency_s <= 0.0 || way_clear(points_robot_m, velocity, previous, command, 0.0, latency_s + hold_s, keep_m));
}

bool StoppingSweep::way_clear(const std::vector<Eigen::Vector2d>& points_robot_m, const VelocityCommand& velocity,
                              const VelocityCommand& previous, const VelocityCommand& command, double takes_over_s,
                              double stop_from_s, double keep_m) const {
  const Footprint& footprint = robot_.footprint;
  const double reach_m = footprint.circumradius_m() + std::max(0.0, keep_m);
  const MotionLimits& limits = robot_.limits;

  // The poses of the way, to rest or for kLongestWay_s, and the box their centres keep to.
  std::vector<Pose2>& way = way_;
  way.clear();
  Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();
  Pose2 T_now_robot;
  VelocityCommand v = velocity;
  for (double t_s = 0.0; t_s < kLongestWay_s;) {
    VelocityCommand target = t_s < takes_over_s ? previous : command;
    if (t_s >= stop_from_s) {
      target.linear_mps = towards_rest(command.linear_mps, limits.max_linear_accel_mps2 * (t_s - stop_from_s));
      target.angular_radps = towards_rest(command.angular_radps, limits.max_angular_accel_radps2 * (t_s - stop_from_s));
      if (target.linear_mps == 0.0 && target.angular_radps == 0.0 && std::abs(v.linear_mps) < kRestLinear_mps &&
          std::abs(v.angular_radps) < kRestAngular_radps) {
        break;
      }
    }
    const double corner_speed_mps = std::abs(v.linear_mps) + std::abs(v.angular_radps) * footprint.circumradius_m();
    const double dt_s = std::clamp(kStep_m / std::max(corner_speed_mps, 1e-9), kShortestStep_s, kLongestStep_s);
    v = follow_command(robot_, v, target, dt_s);
    T_now_robot = integrate_unicycle(T_now_robot, v, dt_s);
    t_s += dt_s;
    way.push_back(T_now_robot);
    low = low.cwiseMin(T_now_robot.translation_m);
    high = high.cwiseMax(T_now_robot.translation_m);
  }
  // Only a point within reach of that box comes within reach of a pose (a nanometre
  // added against rounding); most points are not, and are looked at once, not per pose.
  std::vector<Eigen::Vector2d>& near = near_;
  near.clear();
  const double box_reach_m = reach_m + 1e-9;
  for (const Eigen::Vector2d& p : points_robot_m) {
    if ((p - p.cwiseMax(low).cwiseMin(high)).squaredNorm() <= box_reach_m * box_reach_m) near.push_back(p);
  }
  if (near.empty()) return true;
  for (const Pose2& T_pose_robot : way) {
    const RigidTransform2 pose_robot = T_pose_robot.rigid_transform();
    for (const Eigen::Vector2d& p : near) {
      if ((p - T_pose_robot.translation_m).squaredNorm() > reach_m * reach_m) continue;
      if (box_distance_m(footprint, pose_robot.inverse_transform_point(p)) < keep_m) return false;
    }
  }
  return true;
}

}  // namespace formation
