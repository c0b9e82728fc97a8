#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace formation {

/// Which PCL filter removes isolated laser returns (spurious echoes, dust, rain).
enum class OutlierFilterKind {
  kNone,         ///< keep every point
  kRadius,       ///< pcl::RadiusOutlierRemoval: keep points with enough neighbours nearby
  kStatistical,  ///< pcl::StatisticalOutlierRemoval: drop points far from their k neighbours
};

struct OutlierFilterOptions {
  OutlierFilterKind kind = OutlierFilterKind::kRadius;
  /// kRadius: neighbourhood radius [m], > 0.
  double radius_m = 0.15;
  /// kRadius: neighbours (other points) a point needs within radius_m to be kept, >= 1.
  int min_neighbors = 2;
  /// kStatistical: neighbours used for the mean distance, >= 1.
  int mean_k = 8;
  /// kStatistical: a point is dropped when its mean distance exceeds the global mean by
  /// this many standard deviations, > 0.
  double stddev_multiplier = 1.0;
};

/// Removes outliers from the points of one scan with PCL. The PCL types live in the
/// implementation only, so that this header stays light for the code that includes it.
/// Holds its point cloud and search structure between calls to avoid allocating per scan.
class OutlierFilter {
 public:
  explicit OutlierFilter(const OutlierFilterOptions& options);
  ~OutlierFilter();
  OutlierFilter(OutlierFilter&&) noexcept;
  OutlierFilter& operator=(OutlierFilter&&) noexcept;

  /// Writes to `kept` the indices of the points of `points_m` (any frame, metres) that
  /// survive the filter, in ascending order, so the points keep their beam order.
  void filter(const std::vector<Eigen::Vector2d>& points_m, std::vector<std::size_t>* kept);

  const OutlierFilterOptions& options() const { return options_; }

 private:
  struct Impl;
  OutlierFilterOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace formation
