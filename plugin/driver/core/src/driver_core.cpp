#include "formation/driver/driver_core.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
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

namespace {

// The leader's G_L: the planner-reactor on the cfg's map, or the straight line without one.
std::unique_ptr<LeaderAttraction> leader_attraction(const DriverOptions& options) {
  if (!options.is_leader) return nullptr;
  if (options.leader_map) {
    return std::make_unique<PlannerReactor>(options.leader_map->to_occupancy_grid(), options.formation.planner,
                                            options.formation.robot.footprint);
  }
  return std::make_unique<StraightLineAttraction>(options.formation.attraction);
}

}  // namespace

DriverCore::DriverCore(const DriverOptions& options)
    : options_(options),
      cycle_(options.formation, options.self, leader_attraction(options)),
      team_(options.formation.formation.robot_count()) {
  if (options_.is_leader && options_.initial_goal) set_goal(*options_.initial_goal);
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
  cycle_.attraction()->set_goal(goal.position_world_m);
}

namespace {

// The scan-paced rule's fractions of the control period (DriverCore::cycle_due).
constexpr double kScanSpacingOfPeriod = 0.75;
constexpr double kSilentLaserPeriods = 1.5;

}  // namespace

std::string DriverTiming::describe() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu cycles (%zu without a new scan): period %.0f ms mean, %.0f max; scan age %.0f ms mean, %.0f max; "
                "compute %.1f ms mean, %.1f max",
                cycles, without_new_scan, 1000.0 * mean_period_s, 1000.0 * max_period_s, 1000.0 * mean_scan_age_s,
                1000.0 * max_scan_age_s, 1000.0 * mean_compute_s, 1000.0 * max_compute_s);
  return line;
}

bool DriverCore::cycle_due(double now_s) const {
  const double period_s = options_.formation.controller.control_period_s;
  if (!last_cycle_s_) return true;
  const bool new_scan = scan_ && (!last_cycle_scan_stamp_s_ ||
                                  scan_->stamp_s - *last_cycle_scan_stamp_s_ >= kScanSpacingOfPeriod * period_s - 1e-9);
  return new_scan || now_s - *last_cycle_s_ >= kSilentLaserPeriods * period_s - 1e-9;
}

DriverTiming DriverCore::take_timing() {
  DriverTiming t = timing_;
  if (periods_ > 0) t.mean_period_s = period_sum_s_ / static_cast<double>(periods_);
  if (aged_scans_ > 0) t.mean_scan_age_s = scan_age_sum_s_ / static_cast<double>(aged_scans_);
  if (t.cycles > 0) t.mean_compute_s = compute_sum_s_ / static_cast<double>(t.cycles);
  timing_ = DriverTiming{};
  period_sum_s_ = scan_age_sum_s_ = compute_sum_s_ = 0.0;
  periods_ = aged_scans_ = 0;
  return t;
}

DriverCycle DriverCore::cycle(double now_s) {
  const auto wall_start = std::chrono::steady_clock::now();
  // Pacing and timing: what this cycle's clock and scan were.
  const bool new_scan = scan_ && (!last_cycle_scan_stamp_s_ || scan_->stamp_s > *last_cycle_scan_stamp_s_);
  if (last_cycle_s_) {
    const double period_s = now_s - *last_cycle_s_;
    period_sum_s_ += period_s;
    ++periods_;
    timing_.max_period_s = std::max(timing_.max_period_s, period_s);
  }
  if (scan_) {
    const double age_s = now_s - scan_->stamp_s;
    scan_age_sum_s_ += age_s;
    ++aged_scans_;
    timing_.max_scan_age_s = std::max(timing_.max_scan_age_s, age_s);
    last_cycle_scan_stamp_s_ = scan_->stamp_s;
  }
  last_cycle_s_ = now_s;
  ++timing_.cycles;
  if (!new_scan) ++timing_.without_new_scan;
  DriverCycle result = run_cycle(now_s);
  const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  compute_sum_s_ += compute_s;
  timing_.max_compute_s = std::max(timing_.max_compute_s, compute_s);
  return result;
}

DriverCycle DriverCore::run_cycle(double now_s) {
  DriverCycle result;
  // A leader without a goal is idle; a follower drives once it knows where it is and has
  // heard from a teammate.
  result.active = options_.is_leader
                      ? goal_.has_value()
                      : own_.has_value() && std::any_of(team_.begin(), team_.end(), [](const auto& s) { return s.has_value(); });
  if (!options_.is_leader && !result.active) result.waiting_for = own_ ? "a teammate's state" : "its own state";
  if (!result.active || !own_) return result;
  const InputCheckOptions& timeouts = options_.formation.controller.inputs;
  ControlInput& input = input_;
  input.now_s = now_s;
  input.own = *own_;
  // An input device that stalls leaves the robot without a position: its state counts as
  // invalid, and the controller brakes (SafeStopReason::kOwnStateInvalid).
  if (now_s - own_->stamp_s > timeouts.teammate_timeout_s) {
    input.own.T_world_robot.translation_m.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  // Odometry that has gone quiet is not used: the memory falls back to the world frame
  // (and forgets, since its frame changed).
  input.T_odom_robot.reset();
  input.odometry_stamp_s.reset();
  if (T_odom_robot_ && now_s - odometry_stamp_s_ <= timeouts.teammate_timeout_s) {
    input.T_odom_robot = T_odom_robot_;
    input.odometry_stamp_s = odometry_stamp_s_;
  }
  input.scan = scan_ ? &*scan_ : nullptr;
  input.team = team_;
  const ControlOutput& output = cycle_.step(&input);
  if (options_.is_leader) {
    result.status = cycle_.attraction_status();
    result.goal_reached = result.status == AttractionStatus::kGoalReached;
    if (const std::optional<PlanView> plan = cycle_.plan()) {
      result.waypoints_world_m = cycle_.plan_path_world_m();
      result.plan_valid = plan->valid;
    }
  }
  result.command = {output.command.linear_mps, 0.0, output.command.angular_radps};
  result.safe_stop = output.diagnostics.safe_stop;
  if (scan_) {
    PlayerLaserScan used = player_scan_;
    std::fill(used.ranges_m.begin(), used.ranges_m.end(), used.max_range_m);
    const ScanPoints& kept = output.diagnostics.scan.kept;
    for (std::size_t k = 0; k < kept.beam_indices.size(); ++k) {
      const std::size_t beam = kept.beam_indices[k];
      if (beam < used.ranges_m.size()) used.ranges_m[beam] = player_scan_.ranges_m[beam];
    }
    result.used_scan = std::move(used);
  }
  return result;
}

}  // namespace formation::driver
