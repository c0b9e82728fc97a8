#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "formation/common/laser_scan.h"

namespace formation {

/// The returns of one scan that lie inside the security zone, in the robot frame, in
/// beam order (which split-and-merge relies on).
struct ScanPoints {
  std::vector<Eigen::Vector2d> points_robot_m;
  /// beam_indices[k] is the beam of ranges_m that produced points_robot_m[k].
  std::vector<std::size_t> beam_indices;
  /// Readings that were not returns: NaN, inf, negative, below min range, at or beyond
  /// max range (no echo), or whose point is not finite (non-finite angles or sensor pose).
  std::size_t invalid_readings = 0;
  /// Returns farther than the security distance from the robot centre (paper, IV-A.1).
  std::size_t beyond_security_distance = 0;

  void clear() {
    points_robot_m.clear();
    beam_indices.clear();
    invalid_readings = 0;
    beyond_security_distance = 0;
  }
};

/// Converts `scan` to points in the robot frame, keeping only valid returns whose distance
/// from the robot centre is at most `security_distance_m` [m]. Never fails: bad readings
/// are counted and dropped. `out` is overwritten; its storage is reused.
void extract_scan_points(const LaserScan& scan, double security_distance_m, ScanPoints* out);

}  // namespace formation
