#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "formation/common/pose2.h"
#include "formation/control/free_arc.h"

namespace formation {

/// Where the robot's footprint has lately been: ground that held nothing standing still
/// while the robot was on it, and so the ground a robot whose laser sees ahead only may
/// back up over (a follower giving way, wedged at the narrow passage's mouth beside the
/// one before it; StallRelief's back-off).
///
/// Poses are kept in the memory's frame, the fixed frame the caller places the robot in
/// (the controller's: the robot's odometry frame when it has one, else the world frame of
/// its localisation), the newest `capacity` of them, each kept once the robot has moved
/// `spacing_m` or turned `spacing_rad` from the last one kept. Deterministic: a function
/// of the poses recorded.
class OwnTrack {
 public:
  /// `capacity` > 0 poses, `spacing_m` [m] > 0, `spacing_rad` [rad] > 0.
  OwnTrack(std::size_t capacity, double spacing_m, double spacing_rad);

  /// Records the robot's pose in the memory's frame this cycle (m, rad).
  void record(const Pose2& T_memory_robot);

  /// Forgets every pose: the caller's frame has changed (another source, or a jump).
  void clear();

  /// How far the robot at T_memory_robot can drive back with `footprint` (m, robot frame
  /// centred) along the arc of `curvature_per_m` [1/m] (robot frame, > 0: the arc driven
  /// forward would turn left) while its footprint stays on footprints recorded here or on
  /// its own [m]: the largest multiple of `step_m` up to `horizon_m` for which, at every
  /// multiple up to it, the footprint's outline, sampled at most 5 cm apart corners
  /// included, lies on them. Straight back (curvature 0) the rear edge alone is looked at:
  /// the rest of the outline stays on ground the rear edge or the footprint now covered.
  /// 0 when the first step already leaves the track. (A wall corner could reach between
  /// two samples by at most a few millimetres.)
  double free_distance_back_m(const Pose2& T_memory_robot, const Footprint& footprint, double horizon_m,
                              double step_m, double curvature_per_m = 0.0) const;

  /// Where the robot was when last `distance_m` [m] or more from where it is, at
  /// T_memory_robot: the newest recorded position that far from it, in the robot frame
  /// [m]; nullopt when none is.
  std::optional<Eigen::Vector2d> way_back_robot_m(const Pose2& T_memory_robot, double distance_m) const;

  std::size_t size() const { return poses_.size(); }

 private:
  bool on_track(const Eigen::Vector2d& point_memory_m, const Footprint& footprint) const;

  std::size_t capacity_;
  double spacing_m_;
  double spacing_rad_;
  std::deque<Pose2> poses_;
};

}  // namespace formation
