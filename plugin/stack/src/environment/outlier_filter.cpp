// The only translation unit of the stack that includes PCL: PCL's headers are heavy, so
// they stay out of every header that other code includes.
#include "formation/environment/outlier_filter.h"

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace formation {

struct OutlierFilter::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::RadiusOutlierRemoval<pcl::PointXYZ> radius;
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> statistical;
  pcl::Indices kept;
};

OutlierFilter::OutlierFilter(const OutlierFilterOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  impl_->radius.setRadiusSearch(options.radius_m);
  impl_->radius.setMinNeighborsInRadius(options.min_neighbors);
  impl_->statistical.setMeanK(options.mean_k);
  impl_->statistical.setStddevMulThresh(options.stddev_multiplier);
}

OutlierFilter::~OutlierFilter() = default;
OutlierFilter::OutlierFilter(OutlierFilter&&) noexcept = default;
OutlierFilter& OutlierFilter::operator=(OutlierFilter&&) noexcept = default;

void OutlierFilter::filter(const std::vector<Eigen::Vector2d>& points_m,
                           std::vector<std::size_t>* kept) {
  kept->clear();
  if (options_.kind == OutlierFilterKind::kNone || points_m.empty()) {
    for (std::size_t k = 0; k < points_m.size(); ++k) kept->push_back(k);
    return;
  }
  pcl::PointCloud<pcl::PointXYZ>& cloud = *impl_->cloud;
  cloud.resize(points_m.size());
  for (std::size_t k = 0; k < points_m.size(); ++k) {
    cloud[k] = pcl::PointXYZ(static_cast<float>(points_m[k].x()),
                             static_cast<float>(points_m[k].y()), 0.0f);
  }
  cloud.width = static_cast<std::uint32_t>(points_m.size());
  cloud.height = 1;  // unorganised: PCL then searches with a k-d tree
  cloud.is_dense = true;

  // Both filters return the kept indices in input order, which keeps the beam order.
  if (options_.kind == OutlierFilterKind::kRadius) {
    impl_->radius.setInputCloud(impl_->cloud);
    impl_->radius.filter(impl_->kept);
  } else {
    impl_->statistical.setInputCloud(impl_->cloud);
    impl_->statistical.filter(impl_->kept);
  }
  kept->assign(impl_->kept.begin(), impl_->kept.end());
}

}  // namespace formation
