// The PCL outlier filters remove isolated returns and keep the beam order.
#include "formation/environment/outlier_filter.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace formation
