#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"

namespace formation {

/// A short memory of the laser's returns, for the braking limit's view of what a forward
/// laser no longer shows: a robot turning on the spot swings its rear corners through
/// ground it saw a moment before and sees no more (the narrow passage, 300 ms cycle: a
/// follower spinning at a funnel met a wall behind its laser's view).
///
/// Returns are kept in the memory's frame, a fixed frame the caller places the robot in
/// (the controller's: the robot's odometry frame when it has one, else the world frame of
/// its localisation), one per cell of a 2 cm grid of that frame (the newest), for
/// `memory_s` seconds of the robot's motion and while within `radius_m` of the robot's
/// centre. The memory's clock runs only while the robot's centre moves: a robot standing
/// or turning on the spot keeps the walls round it however long it waits (one waiting at a
/// funnel for more than 3 s forgot the wall behind it and turned into it). Relative to the
/// robot the returns are as good as the frame's pose of the robot is over that time:
/// odometry's is smooth from cycle to cycle, a localisation's jitters by its noise.
/// Deterministic: the same calls give the same points in the same order.
class RecentReturns {
 public:
  /// `memory_s` [s] >= 0 (0 remembers nothing), `radius_m` [m] > 0.
  RecentReturns(double memory_s, double radius_m);

  /// Appends to `points_robot_m` (robot frame at T_memory_robot, m) every remembered return
  /// younger than memory_s on the memory's clock (as of the last record()) and within
  /// radius_m whose bearing from the sensor no reading of `scan` covers: outside its
  /// angular range, or on a beam whose reading is invalid. Where `scan` has a valid reading the scan itself is the newer
  /// word, so remembered returns there (a teammate or person since gone) are not used.
  void append_unseen(const LaserScan& scan, const Pose2& T_memory_robot,
                     std::vector<Eigen::Vector2d>* points_robot_m) const;

  /// Remembers `returns_robot_m` (robot frame at T_memory_robot, the robot's pose in the
  /// memory's frame, m) as seen at `scan_stamp_s` [s] and forgets returns older than
  /// memory_s before `now_s` or farther than radius_m from the robot. A scan whose stamp is not newer than the last one recorded is not
  /// recorded again (a repeated scan would be placed by the robot's newer pose).
  void record(const std::vector<Eigen::Vector2d>& returns_robot_m, const Pose2& T_memory_robot, double scan_stamp_s,
              double now_s);

  /// Forgets every return: the caller's frame has changed (another source, or a jump), so
  /// what is remembered would be placed wrongly.
  void clear();

  /// How many returns are remembered.
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::uint64_t cell;  // the cell's two 32-bit indices
    Eigen::Vector2d point_memory_m;
    double clock_s;  // the memory's clock when it was recorded
  };

  double memory_s_;
  double radius_m_;
  bool any_recorded_ = false;
  double last_stamp_s_ = 0.0;
  // The memory's clock [s], running only while the robot moves, and the time and position
  // of the last record().
  double clock_s_ = 0.0;
  std::optional<std::pair<double, Eigen::Vector2d>> last_update_;
  std::vector<Entry> entries_;  // sorted by cell, one per cell
  std::vector<Entry> incoming_;  // record()'s storage, reused: the new scan's returns
  std::vector<Entry> merged_;    // and the merge of those with entries_
};

}  // namespace formation
