#pragma once

#include <initializer_list>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/control/control_input.h"
#include "formation/control/free_arc.h"
#include "formation/control/input_check.h"
#include "formation/control/memory_frame.h"
#include "formation/control/recent_returns.h"
#include "formation/control/stopping_sweep.h"
#include "formation/environment/scan_points.h"
#include "formation/motion/motion_generator.h"
#include "formation/robot/robot_model.h"

namespace formation {

/// Options of the braking limit (YAML `controller.governor.braking_limit`).
struct BrakingLimitOptions {
  /// Whether the limit is on. Off, the robot follows its forces alone, as in the paper.
  bool enabled = true;
  /// Free distance kept in front of the footprint when stopped [m], >= 0. Teammates' zones
  /// are widened by it on every side.
  double stop_margin_m = 0.15;
  /// How many standard deviations of the error between this robot's position estimate and
  /// a teammate's widen that teammate's zone, >= 0: the zone's margin is the larger of
  /// stop_margin_m and k sqrt(s_own^2 + s_teammate^2), from the states' position_sigma_m
  /// (0 where a localiser reports none, as through Player's position2d).
  double teammate_position_sigmas = 3.0;
  /// How long the laser's returns are remembered [s of the robot's motion], >= 0 (0: not
  /// at all). Remembered returns that no valid reading of the current scan covers, beside
  /// and behind a forward laser's view, count as returns (RecentReturns).
  double return_memory_s = 3.0;
};

/// The speed v that stops within `room` when the motion goes on at v for `on_for_s` [s]
/// before it decelerates at `deceleration`: v T + v^2 / (2 a) = room. Linear (room m, a
/// m/s^2, v m/s) or angular (rad, rad/s^2, rad/s).
double stopping_speed(double room, double deceleration, double on_for_s);

/// How far the robot with `footprint` can drive forward before it touches one of `points`
/// (robot frame) [m]: the smallest of the distance straight ahead and those along the
/// arcs of `curvatures_per_m` (1/m, positive turning left; 0 adds nothing to straight
/// ahead), each as free_arc_length_m computes it up to BrakingLimit::kHorizon_m in
/// BrakingLimit::kArcStep_m steps; +inf when no path reaches a point, 0 when one is under
/// the footprint already.
double free_distance_ahead_m(const ScanPoints& points, std::initializer_list<double> curvatures_per_m,
                             const Footprint& footprint);

/// The safety governor's main constraint, beyond the paper: the command's speeds are held
/// to what lets the robot's footprint stop short of everything it knows of.
///
/// What it knows of: the scan's returns, the returns of the last return_memory_s out of
/// the scan's view (RecentReturns, in the memory's frame), and each fresh teammate's zone
/// from the radio: its footprint widened by the stop margin (or by k sigma of the two
/// estimates' error) and stretched along its heading over the way it goes before it can
/// have stopped (on at its reported speed for the report's age and this robot's command
/// hold, then braking). A forward laser does not see a teammate beside the robot.
///
/// The forward speed v stops before the nearest of those points its footprint would reach,
/// less the stop margin: v T + v^2 / (2a) = room, over straight ahead, the arc the robot
/// is on, the arc of this cycle's command and, when the cap slows that command, the arc of
/// the slowed one (its turn rate stays, so its arc is tighter). The yaw rate stops a turn
/// in place 3 degrees before a corner meets a point, turning on for a control period and
/// the actuators' time constant before it brakes. A robot faster than a T does not turn
/// onto a new arc it could not stop on while the arc it is on is longer: it holds its
/// curvature. Last, the stopping sweep follows the base from its reported velocity through
/// the command's latency, hold and stop, behind the actuators' lag, and lowers the forward
/// cap, then the turn's, until that way keeps 1 cm off every point (StoppingSweep). Reasons
/// and measurements: docs/decisions.md, "Braking-distance limit", "The stopping sweep".
class BrakingLimit {
 public:
  /// How far along an arc the limit looks [m], and its step [m]: the free distance errs
  /// short by less than a step.
  static constexpr double kHorizon_m = 1.5;
  static constexpr double kArcStep_m = 0.02;

  BrakingLimit(const BrakingLimitOptions& options, const RobotModel& robot);

  /// The caps on this cycle's command. `placed_scan` is the scan as EnvironmentStage placed
  /// it, diag->scan its processing, `frame` the robot's pose in the memory's frame; the
  /// command is diag->total_robot_N through `motion` over `dt_s` [s], and may stay on for
  /// `hold_s` [s] (CommandHold) after its latency. Remembers this scan's returns off the
  /// teammates' zones, and writes the free distances and turns into `diag`.
  SpeedCaps limit(const ControlInput& input, const InputCheck& inputs, const LaserScan& placed_scan,
                  const MemoryFrame::Update& frame, const MotionGenerator& motion, double dt_s, double hold_s,
                  ControlDiagnostics* diag);

  /// How far the robot can drive back, up to `reach_m`, along the arc of `curvature_per_m`
  /// [1/m] (as OwnTrack's; 0: straight) before it comes within the stop margin of a point
  /// the last limit() knew of [m], the margin taken off.
  double free_distance_back_m(double reach_m, double curvature_per_m);

  /// The memory's frame changed or jumped: forget the remembered returns.
  void forget() { recent_returns_.clear(); }
  /// Appends the remembered returns `placed_scan` does not cover (robot frame at
  /// frame.T_memory_robot, m), as of the last cycle.
  void append_remembered_unseen(const LaserScan& placed_scan, const MemoryFrame::Update& frame,
                                std::vector<Eigen::Vector2d>* points_robot_m) const {
    recent_returns_.append_unseen(placed_scan, frame.T_memory_robot, points_robot_m);
  }
  std::size_t remembered_returns() const { return recent_returns_.size(); }
  const BrakingLimitOptions& options() const { return options_; }

 private:
  // A teammate's zone: a footprint at T_robot_zone (robot frame).
  struct TeammateZone {
    RigidTransform2 T_robot_zone;
    Footprint footprint;
  };
  void gather(const ControlInput& input, const InputCheck& inputs, const LaserScan& placed_scan,
              const MemoryFrame::Update& frame, double hold_s, ControlDiagnostics* diag);
  // Lowers the forward cap, then the turn's, until the command's stopping sweep from the
  // robot's reported velocity is clear of this cycle's points (StoppingSweep).
  void keep_sweep_clear(const ControlInput& input, const MotionGenerator& motion, const Eigen::Vector2d& force_robot_N,
                        double dt_s, double hold_s, SpeedCaps* caps, ControlDiagnostics* diag) const;

  BrakingLimitOptions options_;
  RobotModel robot_;
  RecentReturns recent_returns_;
  StoppingSweep sweep_;
  ScanPoints obstacles_;                                 // this cycle's points, storage reused
  std::vector<TeammateZone> teammate_zones_;             // this cycle's, storage reused
  std::vector<Eigen::Vector2d> static_returns_robot_m_;  // the scan's returns off those zones
  std::vector<Eigen::Vector2d> mirrored_robot_m_;        // obstacles_ with x reversed
};

}  // namespace formation
