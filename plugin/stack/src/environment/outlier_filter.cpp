// The only translation unit of the stack that includes PCL: PCL's headers are heavy, so
// they stay out of every header that other code includes.
#include "formation/environment/outlier_filter.h"

#include <algorithm>
#include <cmath>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/brute_force.h>
#include <pcl/search/kdtree.h>

namespace formation {
namespace {

using Point = pcl::PointXYZ;
using Searcher = pcl::search::Search<Point>;

// pcl::RadiusOutlierRemoval and pcl::StatisticalOutlierRemoval always search with a FLANN
// k-d tree (their searcher member is private in PCL 1.13), and FLANN costs about 2.7 us a
// query while PCL's brute-force search costs about 1.3 ns a point pair. For the few hundred
// returns of a laser scan brute force is faster up to about 2000 points, so the filter
// applies PCL's two rules here over pcl::search, with PCL's brute-force search for clouds
// of up to this many points and its k-d tree above. tests/unit/environment/
// outlier_filter_test.cpp checks that the result equals PCL's own filter classes.
constexpr std::size_t kBruteForceMaxPoints = 2000;

}  // namespace

struct OutlierFilter::Impl {
  pcl::PointCloud<Point>::Ptr cloud{new pcl::PointCloud<Point>};
  pcl::search::BruteForce<Point> brute_force{false};
  pcl::search::KdTree<Point> kd_tree{false};
  pcl::search::BruteForce<Point> beside_search{false};
  pcl::IndicesPtr beside{new pcl::Indices};
  pcl::Indices neighbours;
  std::vector<float> squared_distances;
  std::vector<float> mean_distances;
};

OutlierFilter::OutlierFilter(const OutlierFilterOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {}

OutlierFilter::~OutlierFilter() = default;
OutlierFilter::OutlierFilter(OutlierFilter&&) noexcept = default;
OutlierFilter& OutlierFilter::operator=(OutlierFilter&&) noexcept = default;

void OutlierFilter::filter(const std::vector<Eigen::Vector2d>& points_m,
                           std::vector<std::size_t>* kept) {
  kept->clear();
  const std::size_t count = points_m.size();
  if (options_.kind == OutlierFilterKind::kNone || count == 0) {
    for (std::size_t k = 0; k < count; ++k) kept->push_back(k);
    return;
  }
  pcl::PointCloud<Point>& cloud = *impl_->cloud;
  cloud.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    cloud[k] = Point(static_cast<float>(points_m[k].x()), static_cast<float>(points_m[k].y()), 0.0f);
  }
  cloud.width = static_cast<std::uint32_t>(count);
  cloud.height = 1;
  cloud.is_dense = true;
  Searcher& searcher = count <= kBruteForceMaxPoints ? static_cast<Searcher&>(impl_->brute_force)
                                                     : static_cast<Searcher&>(impl_->kd_tree);
  searcher.setInputCloud(impl_->cloud);
  pcl::Indices& neighbours = impl_->neighbours;
  std::vector<float>& squared = impl_->squared_distances;

  // Both rules keep points in input order, which keeps the beam order.
  if (options_.kind == OutlierFilterKind::kRadius) {
    // pcl::RadiusOutlierRemoval: keep a point with at least min_neighbors other points
    // within radius_m (the search counts the point itself).
    const int wanted = options_.min_neighbors + 1;
    // A return's neighbours are mostly the beams beside it. With brute force, the points
    // up to `wanted` beams either side are searched first, and the whole cloud only when
    // they hold too few: more points hold at least as many, so the verdict is the same.
    const bool brute_force = count <= kBruteForceMaxPoints;
    const auto enough_beside = [&](std::size_t k) {
      const std::size_t side = static_cast<std::size_t>(wanted);
      impl_->beside->clear();
      for (std::size_t j = k > side ? k - side : 0; j < std::min(count, k + side + 1); ++j) {
        impl_->beside->push_back(static_cast<pcl::index_t>(j));
      }
      impl_->beside_search.setInputCloud(impl_->cloud, impl_->beside);
      return impl_->beside_search.radiusSearch(cloud[k], options_.radius_m, neighbours, squared,
                                               static_cast<unsigned int>(wanted)) >= wanted;
    };
    for (std::size_t k = 0; k < count; ++k) {
      if (brute_force && enough_beside(k)) {
        kept->push_back(k);
        continue;
      }
      const int found = searcher.radiusSearch(cloud[k], options_.radius_m, neighbours, squared,
                                              static_cast<unsigned int>(wanted));
      if (found >= wanted) kept->push_back(k);
    }
    return;
  }

  // pcl::StatisticalOutlierRemoval: the mean distance of each point to its mean_k nearest
  // neighbours; points whose mean exceeds the cloud's mean by stddev_multiplier standard
  // deviations are dropped. Single-precision distances and double sums, as PCL has them.
  // A cloud with fewer than mean_k + 1 points averages over the neighbours it has.
  std::vector<float>& means = impl_->mean_distances;
  means.assign(count, 0.0f);
  const int wanted = options_.mean_k + 1;
  for (std::size_t k = 0; k < count; ++k) {
    const int found = searcher.nearestKSearch(cloud[k], wanted, neighbours, squared);
    if (found <= 1) continue;
    double sum = 0.0;
    for (int j = 1; j < found; ++j) sum += std::sqrt(squared[j]);
    means[k] = static_cast<float>(sum / (found == wanted ? options_.mean_k : found - 1));
  }
  double sum = 0.0, sum_sq = 0.0;
  for (const float mean : means) {
    sum += mean;
    sum_sq += mean * mean;
  }
  const double n = static_cast<double>(count);
  const double variance = count > 1 ? (sum_sq - sum * sum / n) / (n - 1.0) : 0.0;
  const double threshold = sum / n + options_.stddev_multiplier * std::sqrt(std::max(variance, 0.0));
  for (std::size_t k = 0; k < count; ++k) {
    if (means[k] <= threshold) kept->push_back(k);
  }
}

}  // namespace formation
