#pragma once

#include <cstddef>
#include <deque>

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

  /// How far the robot at T_memory_robot can drive straight back with `footprint` (m,
  /// robot frame centred) while its rear edge stays on a footprint recorded here or on
  /// its own [m]: the largest multiple of `step_m` up to `horizon_m` for which the rear
  /// edge, sampled at most 5 cm apart corners included, at every multiple of `step_m` up to it
  /// lies on one. 0 when the first step already leaves the track. (A wall corner could
  /// reach between two samples by at most a few millimetres.)
  double free_distance_back_m(const Pose2& T_memory_robot, const Footprint& footprint, double horizon_m,
                              double step_m) const;

  std::size_t size() const { return poses_.size(); }

 private:
  bool on_track(const Eigen::Vector2d& point_memory_m, const Footprint& footprint) const;

  std::size_t capacity_;
  double spacing_m_;
  double spacing_rad_;
  std::deque<Pose2> poses_;
};

}  // namespace formation
