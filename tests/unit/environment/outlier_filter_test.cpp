// The PCL outlier filters remove isolated returns and keep the beam order.
#include "formation/environment/outlier_filter.h"

#include <random>

#include <gtest/gtest.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace formation {
namespace {

std::vector<Eigen::Vector2d> wall_with_a_stray_point() {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 20; ++k) points.emplace_back(1.0, -0.5 + 0.05 * k);
  points.insert(points.begin() + 10, Eigen::Vector2d(0.4, 0.0));  // a speck of dust
  return points;
}

std::vector<std::size_t> all_but(std::size_t skipped, std::size_t count) {
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < count; ++k) {
    if (k != skipped) kept.push_back(k);
  }
  return kept;
}

TEST(OutlierFilter, RadiusFilterDropsTheIsolatedPointInOrder) {
  OutlierFilter filter(OutlierFilterOptions{});
  std::vector<std::size_t> kept;
  filter.filter(wall_with_a_stray_point(), &kept);
  EXPECT_EQ(kept, all_but(10, 21));
}

TEST(OutlierFilter, StatisticalFilterDropsTheIsolatedPointInOrder) {
  OutlierFilterOptions options;
  options.kind = OutlierFilterKind::kStatistical;
  OutlierFilter filter(options);
  std::vector<std::size_t> kept;
  filter.filter(wall_with_a_stray_point(), &kept);
  EXPECT_EQ(kept, all_but(10, 21));
}

TEST(OutlierFilter, NoneKeepsEverythingAndEmptyInputIsFine) {
  OutlierFilterOptions options;
  options.kind = OutlierFilterKind::kNone;
  OutlierFilter filter(options);
  std::vector<std::size_t> kept;
  filter.filter(wall_with_a_stray_point(), &kept);
  EXPECT_EQ(kept.size(), 21u);
  OutlierFilter radius(OutlierFilterOptions{});
  radius.filter({}, &kept);
  EXPECT_TRUE(kept.empty());
}

TEST(OutlierFilter, IsReusableAcrossScansOfDifferentSizes) {
  OutlierFilter filter(OutlierFilterOptions{});
  std::vector<std::size_t> kept;
  filter.filter(wall_with_a_stray_point(), &kept);
  std::vector<Eigen::Vector2d> short_wall;
  for (int k = 0; k < 5; ++k) short_wall.emplace_back(0.5 + 0.03 * k, 1.0);
  filter.filter(short_wall, &kept);
  EXPECT_EQ(kept.size(), 5u);
}

// Random scan-like clouds: walls of returns with noise, plus scattered specks.
std::vector<Eigen::Vector2d> random_scan_cloud(std::mt19937* rng, std::size_t count) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t k = 0; k < count; ++k) {
    if (unit(*rng) < 0.1) {
      points.emplace_back(3.0 * unit(*rng) - 1.5, 3.0 * unit(*rng) - 1.5);  // a speck
    } else {
      const double t = static_cast<double>(k) / static_cast<double>(count);
      points.emplace_back(1.0 + noise(*rng), -1.5 + 3.0 * t + noise(*rng));
    }
  }
  return points;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_cloud(const std::vector<Eigen::Vector2d>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f));
  return cloud;
}

// What PCL's own filter class for `options` keeps of `points`.
std::vector<std::size_t> kept_by_pcl(const std::vector<Eigen::Vector2d>& points,
                                     const OutlierFilterOptions& options) {
  pcl::Indices kept;
  if (options.kind == OutlierFilterKind::kRadius) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> reference;
    reference.setRadiusSearch(options.radius_m);
    reference.setMinNeighborsInRadius(options.min_neighbors);
    reference.setInputCloud(to_cloud(points));
    reference.filter(kept);
  } else {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> reference;
    reference.setMeanK(options.mean_k);
    reference.setStddevMulThresh(options.stddev_multiplier);
    reference.setInputCloud(to_cloud(points));
    reference.filter(kept);
  }
  return std::vector<std::size_t>(kept.begin(), kept.end());
}

std::vector<std::size_t> kept_by_ours(const std::vector<Eigen::Vector2d>& points,
                                      const OutlierFilterOptions& options) {
  OutlierFilter filter(options);
  std::vector<std::size_t> kept;
  filter.filter(points, &kept);
  return kept;
}

// The filter applies PCL's rules over PCL's search structures for speed; PCL's own filter
// classes are the reference it must agree with, point for point.
TEST(OutlierFilter, RadiusRuleEqualsPclRadiusOutlierRemoval) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const auto points = random_scan_cloud(&rng, 20 + 10 * trial);
    OutlierFilterOptions options;
    options.radius_m = 0.05 + 0.005 * trial;
    options.min_neighbors = 1 + trial % 4;
    EXPECT_EQ(kept_by_ours(points, options), kept_by_pcl(points, options)) << "trial " << trial;
  }
}

TEST(OutlierFilter, StatisticalRuleEqualsPclStatisticalOutlierRemoval) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const auto points = random_scan_cloud(&rng, 20 + 10 * trial);
    OutlierFilterOptions options;
    options.kind = OutlierFilterKind::kStatistical;
    options.mean_k = 2 + trial % 8;
    options.stddev_multiplier = 0.5 + 0.05 * trial;
    const std::vector<std::size_t> ours = kept_by_ours(points, options);
    EXPECT_LT(ours.size(), points.size()) << "trial " << trial;  // the specks go
    EXPECT_EQ(ours, kept_by_pcl(points, options)) << "trial " << trial;
  }
}

TEST(OutlierFilter, LargeCloudsUseTheKdTreeAndAgreeToo) {
  std::mt19937 rng(3);
  const auto points = random_scan_cloud(&rng, 2500);
  OutlierFilterOptions options;
  options.radius_m = 0.02;
  const std::vector<std::size_t> ours = kept_by_ours(points, options);
  EXPECT_LT(ours.size(), points.size());
  EXPECT_EQ(ours, kept_by_pcl(points, options));
}

}  // namespace
}  // namespace formation
