#pragma once

#include <cstddef>

#include <Eigen/Core>

namespace formation {

/// A straight line segment fitted to laser returns, in the frame of the points it was
/// fitted to (the robot frame in the scan pipeline) [m].
struct LineSegment {
  /// Projection of the first point (in beam order) onto the fitted line.
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  /// Projection of the last point onto the fitted line.
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();
  /// Number of returns it was fitted to.
  std::size_t point_count = 0;
  /// Root-mean-square orthogonal distance of those returns to the line [m].
  double fit_rms_m = 0.0;

  double length_m() const { return (end_m - start_m).norm(); }
  /// Unit vector from start to end.
  Eigen::Vector2d direction() const { return (end_m - start_m).normalized(); }
};

}  // namespace formation
