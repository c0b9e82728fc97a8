#include "harness/sim/segment_world.h"

#include <cmath>
#include <algorithm>
#include <limits>

namespace harness {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

std::vector<Wall> block_walls(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

double SegmentWorld::ray_distance_m(const Eigen::Vector2d& origin_world_m,
                                    const Eigen::Vector2d& direction_world) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Wall& wall : walls_) {
    const Eigen::Vector2d edge = wall.end_world_m - wall.start_world_m;
    const double denominator = cross(direction_world, edge);
    if (std::abs(denominator) < 1e-15) continue;  // parallel
    const Eigen::Vector2d to_start = wall.start_world_m - origin_world_m;
    const double t = cross(to_start, edge) / denominator;            // along the ray
    const double u = cross(to_start, direction_world) / denominator;  // along the wall
    if (t >= 0.0 && u >= 0.0 && u <= 1.0 && t < nearest) nearest = t;
  }
  return nearest;
}

double SegmentWorld::clearance_m(const Eigen::Vector2d& p_world_m) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Wall& wall : walls_) {
    const Eigen::Vector2d edge = wall.end_world_m - wall.start_world_m;
    const double length_sq = edge.squaredNorm();
    const double u = length_sq > 0.0 ? std::clamp((p_world_m - wall.start_world_m).dot(edge) / length_sq, 0.0, 1.0) : 0.0;
    nearest = std::min(nearest, (wall.start_world_m + u * edge - p_world_m).norm());
  }
  return nearest;
}

formation::LaserScan SegmentWorld::scan(const formation::Pose2& T_world_robot, const LaserSpec& laser,
                                        double stamp_s) const {
  formation::LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.start_angle_rad = laser.start_angle_rad;
  scan.angle_increment_rad = laser.angle_increment_rad;
  scan.min_range_m = laser.min_range_m;
  scan.max_range_m = laser.max_range_m;
  scan.T_robot_sensor = laser.T_robot_sensor;
  scan.ranges_m.resize(laser.beam_count);
  const formation::Pose2 T_world_sensor = T_world_robot.compose(laser.T_robot_sensor);
  for (std::size_t k = 0; k < laser.beam_count; ++k) {
    const double angle_world = T_world_sensor.heading_rad + scan.beam_angle_rad(k);
    const double distance =
        ray_distance_m(T_world_sensor.translation_m, {std::cos(angle_world), std::sin(angle_world)});
    scan.ranges_m[k] = std::min(distance, laser.max_range_m);
  }
  return scan;
}

formation::OccupancyGrid SegmentWorld::rasterise(const formation::GridGeometry& geometry) const {
  formation::OccupancyGrid grid(geometry);
  // Walk each wall in steps of a tenth of a cell: every cell it enters is marked.
  const double step = 0.1 * geometry.resolution_m;
  for (const Wall& wall : walls_) {
    const Eigen::Vector2d edge = wall.end_world_m - wall.start_world_m;
    const int steps = std::max(1, static_cast<int>(std::ceil(edge.norm() / step)));
    for (int k = 0; k <= steps; ++k) {
      const formation::CellIndex c = geometry.cell_of(wall.start_world_m + edge * (static_cast<double>(k) / steps));
      if (geometry.contains(c)) grid.set_occupied(c, true);
    }
  }
  return grid;
}

}  // namespace harness
