#pragma once

#include <cmath>

#include <Eigen/Core>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"

namespace formation {

/// One beam of a scan as a ray in world: from the sensor, along a unit direction, as far
/// as its echo or, without one, its maximum range.
struct ScanRay {
  Eigen::Vector2d origin_world_m;
  Eigen::Vector2d direction_world;
  double length_m;
  bool ends_on_return;
};

/// Calls `visit(ray)` for every beam of `scan` (taken at T_world_robot) that carries
/// information: returns and no-echo readings; invalid readings and non-finite angles are
/// skipped. The one place the grids read scans from.
template <typename Visit>
void for_each_scan_ray(const LaserScan& scan, const Pose2& T_world_robot, const Visit& visit) {
  const Pose2 T_world_sensor = T_world_robot.compose(scan.T_robot_sensor);
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const ReadingKind kind = scan.reading_kind(k);
    if (kind == ReadingKind::kInvalid) continue;
    const double angle = T_world_sensor.heading_rad + scan.beam_angle_rad(k);
    if (!std::isfinite(angle) || !T_world_sensor.translation_m.allFinite()) continue;
    const bool is_return = kind == ReadingKind::kReturn;
    visit(ScanRay{T_world_sensor.translation_m, Eigen::Vector2d(std::cos(angle), std::sin(angle)),
                  is_return ? scan.ranges_m[k] : scan.max_range_m, is_return});
  }
}

}  // namespace formation
