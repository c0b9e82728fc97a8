#include "formation/environment/scan_points.h"

#include <cmath>

namespace formation {

void extract_scan_points(const LaserScan& scan, double security_distance_m, ScanPoints* out) {
  out->clear();
  const double security_distance_sq = security_distance_m * security_distance_m;
  const RigidTransform2 T_robot_sensor = scan.T_robot_sensor.rigid_transform();
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double range_m = scan.ranges_m[k];
    if (scan.reading_kind(k) != ReadingKind::kReturn) {
      ++out->invalid_readings;
      continue;
    }
    const double angle_rad = scan.beam_angle_rad(k);
    const Eigen::Vector2d p_sensor(range_m * std::cos(angle_rad), range_m * std::sin(angle_rad));
    const Eigen::Vector2d p_robot = T_robot_sensor.transform_point(p_sensor);
    if (!p_robot.allFinite()) {  // a non-finite beam angle or sensor pose
      ++out->invalid_readings;
      continue;
    }
    if (p_robot.squaredNorm() > security_distance_sq) {
      ++out->beyond_security_distance;
      continue;
    }
    out->points_robot_m.push_back(p_robot);
    out->beam_indices.push_back(k);
  }
}

}  // namespace formation
