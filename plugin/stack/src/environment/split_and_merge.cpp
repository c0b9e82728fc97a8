#include "formation/environment/split_and_merge.h"

#include <cmath>

namespace formation {
namespace {

struct IndexRange {
  std::size_t first;
  std::size_t last;  // inclusive
};

double distance_to_chord(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d chord = b - a;
  const double length = chord.norm();
  if (length < 1e-12) return (p - a).norm();
  return std::abs(chord.x() * (p.y() - a.y()) - chord.y() * (p.x() - a.x())) / length;
}

// Iterative end-point fit: splits [first, last] at the point farthest from the chord while
// that point is farther than the split distance. The split point ends the left piece and
// starts the right one, so two walls meeting at a corner both reach the corner.
void split(const std::vector<Eigen::Vector2d>& points, IndexRange range, double split_distance_m,
           std::vector<IndexRange>* pieces) {
  double worst_distance = -1.0;
  std::size_t worst = range.first;
  for (std::size_t k = range.first + 1; k < range.last; ++k) {
    const double distance = distance_to_chord(points[k], points[range.first], points[range.last]);
    if (distance > worst_distance) {
      worst_distance = distance;
      worst = k;
    }
  }
  if (worst_distance > split_distance_m) {
    split(points, {range.first, worst}, split_distance_m, pieces);
    split(points, {worst, range.last}, split_distance_m, pieces);
  } else {
    pieces->push_back(range);
  }
}

struct LineFit {
  Eigen::Vector2d centroid;
  Eigen::Vector2d direction;  // unit
  double max_residual_m;
  double rms_residual_m;
};

// Total least squares: the line through the centroid along the principal axis.
LineFit fit_line(const std::vector<Eigen::Vector2d>& points, std::size_t first, std::size_t last) {
  const double n = static_cast<double>(last - first + 1);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (std::size_t k = first; k <= last; ++k) centroid += points[k];
  centroid /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const Eigen::Vector2d d = points[k] - centroid;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  // Orient the line from the first point towards the last, so segments follow scan order.
  if ((points[last] - points[first]).dot(direction) < 0.0) direction = -direction;
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  double max_residual = 0.0, sum_sq = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const double r = std::abs((points[k] - centroid).dot(normal));
    max_residual = std::max(max_residual, r);
    sum_sq += r * r;
  }
  return {centroid, direction, max_residual, std::sqrt(sum_sq / n)};
}

double angle_between_lines(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return std::acos(std::min(1.0, std::abs(u.dot(v))));
}

}  // namespace

LineSegment fit_segment(const std::vector<Eigen::Vector2d>& points_m, std::size_t first,
                        std::size_t last) {
  const LineFit fit = fit_line(points_m, first, last);
  const auto project = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d {
    return fit.centroid + (p - fit.centroid).dot(fit.direction) * fit.direction;
  };
  LineSegment segment;
  segment.start_m = project(points_m[first]);
  segment.end_m = project(points_m[last]);
  segment.point_count = last - first + 1;
  segment.fit_rms_m = fit.rms_residual_m;
  return segment;
}

std::vector<LineSegment> split_and_merge(const std::vector<Eigen::Vector2d>& points_m,
                                         const SplitAndMergeOptions& options) {
  std::vector<LineSegment> segments;
  if (points_m.size() < 2) return segments;

  // 1. Clusters of consecutive points without gaps wider than max_point_gap_m.
  std::vector<IndexRange> pieces;
  std::size_t cluster_start = 0;
  for (std::size_t k = 1; k <= points_m.size(); ++k) {
    const bool ends = k == points_m.size() ||
                      (points_m[k] - points_m[k - 1]).norm() > options.max_point_gap_m;
    if (!ends) continue;
    if (k - 1 > cluster_start) split(points_m, {cluster_start, k - 1}, options.split_distance_m, &pieces);
    cluster_start = k;
  }

  // 2. Merge neighbouring pieces (sharing their boundary point) that are collinear.
  std::vector<IndexRange> merged;
  for (const IndexRange& piece : pieces) {
    if (!merged.empty() && merged.back().last == piece.first) {
      const IndexRange& previous = merged.back();
      const LineFit a = fit_line(points_m, previous.first, previous.last);
      const LineFit b = fit_line(points_m, piece.first, piece.last);
      // A piece too short to be kept has no reliable direction (a noisy end point split
      // off a wall): for it the union's residual alone decides.
      const auto too_short = [&](const IndexRange& r) {
        return r.last - r.first + 1 < static_cast<std::size_t>(options.min_points);
      };
      const bool parallel = too_short(previous) || too_short(piece) ||
                            angle_between_lines(a.direction, b.direction) < options.merge_max_angle_rad;
      if (parallel && fit_line(points_m, previous.first, piece.last).max_residual_m <
                          options.merge_max_distance_m) {
        merged.back().last = piece.last;
        continue;
      }
    }
    merged.push_back(piece);
  }

  // 3. Fit and keep the pieces with enough points.
  for (const IndexRange& piece : merged) {
    if (piece.last - piece.first + 1 < static_cast<std::size_t>(options.min_points)) continue;
    segments.push_back(fit_segment(points_m, piece.first, piece.last));
  }
  return segments;
}

}  // namespace formation
