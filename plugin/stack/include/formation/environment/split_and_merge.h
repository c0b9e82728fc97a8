#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/environment/line_segment.h"

namespace formation {

/// Parameters of the split-and-merge segmentation (paper, IV-A.2). The paper tunes them to
/// the size of the obstacles expected; the defaults suit walls and boxes seen by a SICK
/// LMS200 at 1 degree steps within a few metres.
struct SplitAndMergeOptions {
  /// A range of points is split at its farthest point when that point lies farther than
  /// this from the chord joining the range's ends [m], > 0.
  double split_distance_m = 0.04;
  /// Consecutive points farther apart than this never belong to one segment [m], > 0.
  double max_point_gap_m = 0.25;
  /// Segments fitted to fewer points are discarded, >= 2.
  int min_points = 4;
  /// Merge collinearity: neighbouring segments are merged when their directions differ by
  /// less than this [rad] (not asked of a piece shorter than min_points, whose direction
  /// noise decides) ...
  double merge_max_angle_rad = 0.087;  // 5 degrees
  /// ... and the line fitted to their union leaves no point farther than this [m].
  double merge_max_distance_m = 0.05;
};

/// Splits `points_m` (ordered along the scan, any frame) into line segments: first at gaps
/// wider than max_point_gap_m, then recursively at the farthest point from the chord
/// (iterative end-point fit), then merging neighbouring collinear pieces. Each segment is
/// a total-least-squares fit to its points; its endpoints are the projections of its first
/// and last points. Returns the segments in scan order.
std::vector<LineSegment> split_and_merge(const std::vector<Eigen::Vector2d>& points_m,
                                         const SplitAndMergeOptions& options);

/// Total-least-squares line through points_m[first..last] (inclusive, last > first):
/// endpoints are the projections of the first and last point. Exposed for tests.
LineSegment fit_segment(const std::vector<Eigen::Vector2d>& points_m, std::size_t first,
                        std::size_t last);

}  // namespace formation
