#pragma once

#include <vector>

#include "formation/common/pose2.h"

namespace formation {

/// What one reading of a scan is.
enum class ReadingKind {
  kReturn,   ///< finite, min_range_m <= r < max_range_m: an echo at r
  kNoEcho,   ///< r >= max_range_m (finite or +inf): nothing within range
  kInvalid,  ///< NaN, -inf, negative or below min range: no information
};

/// One planar laser scan, as a SICK LMS200 (or Player's laser interface) delivers it.
///
/// Beam k points at angle start_angle_rad + k * angle_increment_rad in the sensor frame
/// (x forward, counter-clockwise positive) and measured ranges_m[k] [m]. A reading is a
/// return only when it is finite and min_range_m <= r < max_range_m; a reading at or above
/// max_range_m means "nothing seen", and NaN, inf or negative readings are invalid.
struct LaserScan {
  /// Time of the scan on the formation's common clock [s].
  double stamp_s = 0.0;
  double start_angle_rad = 0.0;
  double angle_increment_rad = 0.0;
  double min_range_m = 0.0;
  double max_range_m = 8.0;
  std::vector<double> ranges_m;
  /// Pose of the sensor frame in the robot's body frame.
  Pose2 T_robot_sensor;

  /// Angle of beam k in the sensor frame [rad].
  double beam_angle_rad(std::size_t k) const {
    return start_angle_rad + static_cast<double>(k) * angle_increment_rad;
  }

  /// Classifies reading k. Written so that NaN fails every comparison and is invalid.
  ReadingKind reading_kind(std::size_t k) const {
    const double r = ranges_m[k];
    if (!(r >= min_range_m && r >= 0.0)) return ReadingKind::kInvalid;
    return r < max_range_m ? ReadingKind::kReturn : ReadingKind::kNoEcho;
  }
};

}  // namespace formation
