#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/robot/robot_model.h"

namespace formation {

/// Parameters of the Nearness Diagram (Minguez and Montano, 2004) for a rectangular robot.
struct NearnessDiagramOptions {
  /// Sectors the plane around the robot is divided into, >= 8.
  int sector_count = 180;
  /// The footprint ND keeps clear, centred on the robot's origin (robot frame) [m]: the
  /// robot model's (the config loader sets it from `robot.footprint`).
  Footprint footprint = RobotModel{}.footprint;
  /// Security distance around the footprint: obstacles nearer than this make the
  /// situation a low-safety one [m], > 0.
  double security_distance_m = 0.4;
  /// Gaps: neighbouring sectors whose obstacle distances differ by at least this, or of
  /// which one is empty, bound regions; it is also the width the robot needs to pass
  /// between two obstacles [m], > 2 half_width_m.
  double discontinuity_m = 0.7;
  /// Obstacles farther than this from the robot centre are ignored [m], > 0.
  double max_range_m = 4.0;
};

/// The five situations of ND, and the absence of any way to the goal.
enum class NdSituation {
  kHighSafetyGoalInRegion,   ///< HSGR: drive to the goal
  kHighSafetyWideRegion,     ///< HSWR: drive along the near side of a wide region
  kHighSafetyNarrowRegion,   ///< HSNR: drive through the middle of a narrow region
  kLowSafetyOneSide,         ///< LS1: obstacles inside the security distance on one side
  kLowSafetyTwoSides,        ///< LS2: on both sides
  kNoWay,                    ///< no navigable region: stop
};

const char* to_string(NdSituation situation);

/// The motion ND chooses, robot frame.
struct NdMotion {
  NdSituation situation = NdSituation::kNoWay;
  /// Direction of motion, counter-clockwise from the robot's x axis [rad], in (-pi, pi].
  double direction_rad = 0.0;
  /// Fraction of the top speed, in [0, 1]: 1 in high safety, the nearest obstacle's
  /// distance over the security distance in low safety, reduced as the direction turns
  /// away from the heading (0 from 90 degrees on: turn in place first).
  double speed_fraction = 0.0;
  /// True when an obstacle lay in the footprint's way along the direction, within the
  /// security distance: the speed is then 0, and the robot only turns.
  bool emergency_stop = false;
  /// The region chosen, as sector indices [first, last] counter-clockwise (may wrap).
  int region_first_sector = -1;
  int region_last_sector = -1;
};

/// One reactive step of the Nearness Diagram: from the obstacle points around the robot
/// (robot frame [m], any order, e.g. the returns of a laser scan) and the goal of this
/// step (robot frame [m]), the direction and speed that avoid the obstacles on the way to
/// it. Sectors without points count as free (a 180-degree laser sees nothing behind).
class NearnessDiagram {
 public:
  explicit NearnessDiagram(const NearnessDiagramOptions& options);

  NdMotion step(const std::vector<Eigen::Vector2d>& obstacles_robot_m, const Eigen::Vector2d& goal_robot_m);

  const NearnessDiagramOptions& options() const { return options_; }
  /// Distance from the robot centre to the footprint's edge along sector s's bisector [m].
  double footprint_extent_m(int sector) const { return extent_[sector]; }
  /// Bisector angle of sector s [rad].
  double sector_angle_rad(int sector) const;
  int sector_of(double angle_rad) const;

 private:
  struct Gap {
    int sector;   // the sector on the near (obstacle) side of the gap
    int free_side_sector;
  };

  bool reachable(const Eigen::Vector2d& intermediate_goal_robot_m) const;

  NearnessDiagramOptions options_;
  std::vector<double> extent_;
  // Per-cycle state, kept to avoid allocations.
  std::vector<double> nearest_m_;          // -1 when the sector is empty
  std::vector<Eigen::Vector2d> nearest_point_;
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace formation
