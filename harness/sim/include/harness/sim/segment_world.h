#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/planning/occupancy_grid.h"

namespace harness {

/// A wall: a straight segment in world [m].
struct Wall {
  Eigen::Vector2d start_world_m;
  Eigen::Vector2d end_world_m;
};

/// The four walls of a solid axis-aligned block [x0, x1] x [y0, y1] [m], so that a wall
/// has thickness and a laser sees the faces of a doorway's jambs.
std::vector<Wall> block_walls(double x0, double y0, double x1, double y1);

/// A laser's geometry and noise, as a SICK LMS200 is configured.
struct LaserSpec {
  double start_angle_rad = -M_PI / 2.0;
  double angle_increment_rad = M_PI / 180.0;
  std::size_t beam_count = 181;
  double min_range_m = 0.0;
  double max_range_m = 8.0;
  /// Pose of the sensor in the robot frame.
  formation::Pose2 T_robot_sensor;
};

/// A world made of line-segment walls, ray-cast exactly. Used where geometry is given as
/// segments (synthetic scans in tests, the controller demo); map-based worlds come from
/// occupancy grids.
class SegmentWorld {
 public:
  explicit SegmentWorld(std::vector<Wall> walls) : walls_(std::move(walls)) {}

  const std::vector<Wall>& walls() const { return walls_; }

  /// Distance from `origin_world_m` along the unit direction `direction_world` to the
  /// nearest wall [m], or +inf when the ray hits nothing.
  double ray_distance_m(const Eigen::Vector2d& origin_world_m, const Eigen::Vector2d& direction_world) const;

  /// Smallest distance from `p_world_m` to any wall [m] (+inf without walls).
  double clearance_m(const Eigen::Vector2d& p_world_m) const;

  /// A noise-free scan of `laser` mounted on a robot at `T_world_robot`, stamped
  /// `stamp_s`. Beams that hit nothing within max range read max_range_m (no return).
  formation::LaserScan scan(const formation::Pose2& T_world_robot, const LaserSpec& laser,
                            double stamp_s) const;

  /// An occupancy grid of `geometry` in which every cell a wall passes through is occupied.
  formation::OccupancyGrid rasterise(const formation::GridGeometry& geometry) const;

 private:
  std::vector<Wall> walls_;
};

}  // namespace harness
