#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formation/control/robot_cycle.h"
#include "formation/driver/driver_options.h"

namespace formation::driver {

/// A planar pose or velocity in Player's position2d convention: x, y [m] (or m/s) and
/// yaw [rad] (or rad/s), world frame for poses, robot frame for velocities.
struct PlayerPose2d {
  double px = 0.0;
  double py = 0.0;
  double pa = 0.0;
};

/// A laser scan in Player's laser convention: beam k at min_angle_rad + k *
/// resolution_rad in the laser's frame, ranges [m]; the laser mounted at T_robot_laser.
struct PlayerLaserScan {
  double min_angle_rad = 0.0;
  double resolution_rad = 0.0;
  double max_range_m = 0.0;
  std::vector<double> ranges_m;
};

/// What one control cycle of the driver decided.
struct DriverCycle {
  /// Whether the driver is driving: it has a goal (leader) or follows a leader with one;
  /// an idle driver sends nothing and lets CMD_VEL through.
  bool active = false;
  /// What an idle follower waits for ("its own state", "a teammate's state"), for the log;
  /// empty when active, and for a leader.
  std::string waiting_for;
  /// The velocity for the "output" position2d [m/s, rad/s], robot frame.
  PlayerPose2d command;
  SafeStopReason safe_stop = SafeStopReason::kNone;
  /// The leader's planner status (leader only).
  AttractionStatus status = AttractionStatus::kNoGoal;
  bool goal_reached = false;
  /// The scan as the stack used it: each beam's range where the scan pipeline kept its
  /// return, max range (no echo) where it did not, in the input scan's geometry.
  std::optional<PlayerLaserScan> used_scan;
  /// The leader's global plan, world [m] (empty for followers or without a plan).
  std::vector<Eigen::Vector2d> waypoints_world_m;
  bool plan_valid = false;
};

/// How the driver's cycles went, over a stretch of them (DriverCore::timing): for its log,
/// where a shared computer or a Stage running faster than the drivers shows.
struct DriverTiming {
  std::size_t cycles = 0;
  /// Cycles run on the clock because no new scan came (the laser silent or late).
  std::size_t without_new_scan = 0;
  /// Time between consecutive cycles on the driver's clock [s], mean and largest.
  double mean_period_s = 0.0, max_period_s = 0.0;
  /// The scan's age when its cycle ran (clock minus the scan's stamp) [s], mean and largest.
  double mean_scan_age_s = 0.0, max_scan_age_s = 0.0;
  /// Wall time one cycle of the stack took [s], mean and largest.
  double mean_compute_s = 0.0, max_compute_s = 0.0;

  /// One line for the driver's log, in milliseconds.
  std::string describe() const;
};

/// The formation stack as a Player driver sees it, without Player: data in Player's
/// units and conventions go in, one control cycle comes out. The Player adapter
/// (plugin/driver/player) only moves messages between Player and this class; tests drive
/// it directly.
///
/// Time: every stamp is on the formation's common clock [s] (Player's message
/// timestamps; robots on several machines need synchronised clocks).
class DriverCore {
 public:
  explicit DriverCore(const DriverOptions& options);

  const DriverOptions& options() const { return options_; }

  /// The robot's own pose (world) and velocity (robot frame) from the "input" device.
  void on_own_state(double stamp_s, const PlayerPose2d& pose, const PlayerPose2d& velocity);
  /// The robot's pose in its odometry frame [m, rad] from the "output" device, when
  /// DriverOptions::odometry_from_output; ignored otherwise.
  void on_odometry(double stamp_s, const PlayerPose2d& pose);
  /// A teammate's state from its position2d device (the teammate's own driver).
  void on_teammate_state(RobotIndex robot, double stamp_s, const PlayerPose2d& pose, const PlayerPose2d& velocity);
  /// A scan from the laser mounted at `T_robot_laser` (Player's laser geometry pose).
  void on_scan(double stamp_s, const PlayerLaserScan& scan, const Pose2& T_robot_laser);
  /// A goal for the formation (leader: PLAYER_POSITION2D_CMD_POS or PLAYER_PLANNER_CMD_GOAL).
  void set_goal(const GoalPose& goal);
  const std::optional<GoalPose>& goal() const { return goal_; }

  /// Whether a control cycle is due at `now_s` [s]: the driver is paced by its laser, as
  /// Player's nd and vfh drivers are, so its cycle sees each scan fresh however fast the
  /// world (Stage headless, a busy computer) runs. Due once a scan has come whose stamp is at
  /// least three quarters of a control period after the one the last cycle used (a 10 Hz
  /// laser under a 300 ms period: every third scan); and, with no new scan, 1.5 periods
  /// after the last cycle, so the stack still runs, and brakes, while the laser is silent.
  bool cycle_due(double now_s) const;
  /// Runs one control cycle at `now_s`.
  DriverCycle cycle(double now_s);
  /// How the cycles since the last take_timing() went; resets the count.
  DriverTiming take_timing();
  /// What the last cycle's controller computed (for logs and tests).
  const ControlDiagnostics& diagnostics() const { return cycle_.output().diagnostics; }

 private:
  DriverCycle run_cycle(double now_s);

  DriverOptions options_;
  RobotCycle cycle_;
  std::optional<GoalPose> goal_;
  std::optional<RobotState> own_;
  std::optional<Pose2> T_odom_robot_;
  double odometry_stamp_s_ = 0.0;
  std::optional<LaserScan> scan_;
  PlayerLaserScan player_scan_;
  std::vector<std::optional<RobotState>> team_;
  ControlInput input_;
  // Pacing: when the last cycle ran, and the stamp of the scan it used.
  std::optional<double> last_cycle_s_;
  std::optional<double> last_cycle_scan_stamp_s_;
  // Sums and maxima since the last take_timing().
  DriverTiming timing_;
  double period_sum_s_ = 0.0, scan_age_sum_s_ = 0.0, compute_sum_s_ = 0.0;
  std::size_t periods_ = 0, aged_scans_ = 0;
};

}  // namespace formation::driver
