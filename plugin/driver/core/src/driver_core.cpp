#include "formation/driver/driver_core.h"

#include <algorithm>
#include <limits>

#include "formation/control/straight_line_attraction.h"
#include "formation/planning/planner_reactor.h"

namespace formation::driver {
namespace {

RobotState to_state(double stamp_s, const PlayerPose2d& pose, const PlayerPose2d& velocity) {
  RobotState state;
  state.T_world_robot = Pose2{{pose.px, pose.py}, pose.pa};
  state.linear_velocity_mps = velocity.px;
  state.angular_velocity_radps = velocity.pa;
  state.stamp_s = stamp_s;
  return state;
}

}  // namespace

DriverCore::DriverCore(const DriverOptions& options)
    : options_(options),
      controller_(options.formation, options.self),
      team_(options.formation.formation.robot_count()) {
  if (options_.is_leader) {
    if (options_.leader_map) {
      attraction_ = std::make_unique<PlannerReactor>(options_.leader_map->to_occupancy_grid(), options_.formation.planner);
    } else {
      attraction_ = std::make_unique<StraightLineAttraction>(options_.formation.attraction);
    }
    if (options_.initial_goal) set_goal(*options_.initial_goal);
  }
}

void DriverCore::on_own_state(double stamp_s, const PlayerPose2d& pose, const PlayerPose2d& velocity) {
  own_ = to_state(stamp_s, pose, velocity);
}

void DriverCore::on_odometry(double stamp_s, const PlayerPose2d& pose) {
  if (!options_.odometry_from_output) return;
  T_odom_robot_ = Pose2{{pose.px, pose.py}, pose.pa};
  odometry_stamp_s_ = stamp_s;
}

void DriverCore::on_teammate_state(RobotIndex robot, double stamp_s, const PlayerPose2d& pose,
                                   const PlayerPose2d& velocity) {
  if (robot < team_.size() && robot != options_.self) team_[robot] = to_state(stamp_s, pose, velocity);
}

void DriverCore::on_scan(double stamp_s, const PlayerLaserScan& scan, const Pose2& T_robot_laser) {
  LaserScan converted;
  converted.stamp_s = stamp_s;
  converted.start_angle_rad = scan.min_angle_rad;
  converted.angle_increment_rad = scan.resolution_rad;
  converted.max_range_m = scan.max_range_m;
  converted.min_range_m = 0.0;
  converted.ranges_m = scan.ranges_m;
  converted.T_robot_sensor = T_robot_laser;
  scan_ = std::move(converted);
  player_scan_ = scan;
}

void DriverCore::set_goal(const GoalPose& goal) {
  if (!options_.is_leader) return;
  goal_ = goal;
  attraction_->set_goal(goal.position_world_m);
}

DriverCycle DriverCore::cycle(double now_s) {
  DriverCycle result;
  // A leader without a goal is idle; a follower drives once it knows where it is and has
  // heard from a teammate.
  result.active = options_.is_leader
                      ? goal_.has_value()
                      : own_.has_value() && std::any_of(team_.begin(), team_.end(), [](const auto& s) { return s.has_value(); });
  if (!result.active || !own_) return result;
  const ControllerOptions& timeouts = options_.formation.controller;
  ControlInput input;
  input.now_s = now_s;
  input.own = *own_;
  // An input device that stalls leaves the robot without a position: its state counts as
  // invalid, and the controller brakes (SafeStopReason::kOwnStateInvalid).
  if (now_s - own_->stamp_s > timeouts.teammate_timeout_s) {
    input.own.T_world_robot.translation_m.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  // Odometry that has gone quiet is not used: the memory falls back to the world frame
  // (and forgets, since its frame changed).
  if (T_odom_robot_ && now_s - odometry_stamp_s_ <= timeouts.teammate_timeout_s) input.T_odom_robot = T_odom_robot_;
  input.scan = scan_ ? &*scan_ : nullptr;
  // The leader's planner gets no scan once the laser has gone quiet, and asks to stop
  // (kNoScan); followers judge their scan's age themselves.
  if (options_.is_leader) input.scan = leader_scan_if_fresh(input.scan, now_s, timeouts);
  input.team = team_;
  if (options_.is_leader) {
    input.attraction = attraction_->compute(*own_, input.scan, now_s);
    result.status = input.attraction.status;
    result.goal_reached = result.status == AttractionStatus::kGoalReached;
    if (const auto* planner = dynamic_cast<const PlannerReactor*>(attraction_.get())) {
      result.waypoints_world_m = planner->status().global_path;
      result.plan_valid = planner->status().plan_valid;
    }
  }
  controller_.step(input, &output_);
  result.command = {output_.command.linear_mps, 0.0, output_.command.angular_radps};
  result.safe_stop = output_.diagnostics.safe_stop;
  if (scan_) {
    PlayerLaserScan used = player_scan_;
    std::fill(used.ranges_m.begin(), used.ranges_m.end(), used.max_range_m);
    const ScanPoints& kept = output_.diagnostics.scan.kept;
    for (std::size_t k = 0; k < kept.beam_indices.size(); ++k) {
      const std::size_t beam = kept.beam_indices[k];
      if (beam < used.ranges_m.size()) used.ranges_m[beam] = player_scan_.ranges_m[beam];
    }
    result.used_scan = std::move(used);
  }
  return result;
}

}  // namespace formation::driver
