// Split-and-merge on synthetic scans ray-cast in known geometry: segment counts and
// endpoints within 2 cm of the truth.
#include "formation/environment/split_and_merge.h"

#include <random>

#include <gtest/gtest.h>

#include "formation/environment/scan_points.h"
#include "harness/sim/segment_world.h"

namespace formation {
namespace {

constexpr double kEndpointTolerance_m = 0.02;

// Points of a 181-beam, 180-degree scan of `world` from a robot at the origin facing +x,
// inside `security_m`, with optional Gaussian range noise.
std::vector<Eigen::Vector2d> scan_points(const harness::SegmentWorld& world, double security_m,
                                         double noise_sigma_m = 0.0, unsigned seed = 1) {
  LaserScan scan = world.scan(Pose2{}, harness::LaserSpec{}, 0.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma_m);
  if (noise_sigma_m > 0.0) {
    for (double& r : scan.ranges_m) {
      if (r < scan.max_range_m) r += noise(rng);
    }
  }
  ScanPoints points;
  extract_scan_points(scan, security_m, &points);
  return points.points_robot_m;
}

void expect_near_point(const Eigen::Vector2d& actual, const Eigen::Vector2d& expected, double tol) {
  EXPECT_LT((actual - expected).norm(), tol) << "got (" << actual.transpose() << "), expected ("
                                             << expected.transpose() << ")";
}

TEST(SplitAndMerge, StraightWallIsOneSegment) {
  // A wall across the robot's path, 1 m ahead, seen from y = -1 to 1 within 1.5 m.
  const harness::SegmentWorld world({{{1.0, -3.0}, {1.0, 3.0}}});
  const auto points = scan_points(world, 1.5);
  const auto segments = split_and_merge(points, SplitAndMergeOptions{});
  ASSERT_EQ(segments.size(), 1u);
  // The first and last beams inside 1.5 m: the wall points at |y| <= sqrt(1.5^2 - 1).
  expect_near_point(segments[0].start_m, points.front(), kEndpointTolerance_m);
  expect_near_point(segments[0].end_m, points.back(), kEndpointTolerance_m);
  EXPECT_NEAR(segments[0].start_m.x(), 1.0, 1e-9);
  EXPECT_NEAR(segments[0].end_m.x(), 1.0, 1e-9);
  EXPECT_LT(segments[0].fit_rms_m, 1e-9);
}

TEST(SplitAndMerge, LShapedCornerIsTwoSegmentsMeetingAtTheCorner) {
  // Walls x = 1 (for y < 0.5) and y = 0.5 (for x < 1): corner at (1, 0.5).
  const harness::SegmentWorld world({{{1.0, -3.0}, {1.0, 0.5}}, {{1.0, 0.5}, {-3.0, 0.5}}});
  const auto segments = split_and_merge(scan_points(world, 2.0), SplitAndMergeOptions{});
  ASSERT_EQ(segments.size(), 2u);
  expect_near_point(segments[0].end_m, {1.0, 0.5}, kEndpointTolerance_m);
  expect_near_point(segments[1].start_m, {1.0, 0.5}, kEndpointTolerance_m);
  EXPECT_NEAR(std::abs(segments[0].direction().dot(segments[1].direction())), 0.0, 0.01);
}

TEST(SplitAndMerge, CorridorIsTwoParallelSegments) {
  // Corridor walls at y = -0.8 and y = +0.8; nothing ahead within 1.5 m.
  const harness::SegmentWorld world({{{-5.0, -0.8}, {5.0, -0.8}}, {{-5.0, 0.8}, {5.0, 0.8}}});
  const auto points = scan_points(world, 1.5);
  const auto segments = split_and_merge(points, SplitAndMergeOptions{});
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_NEAR(segments[0].start_m.y(), -0.8, 1e-9);
  EXPECT_NEAR(segments[0].end_m.y(), -0.8, 1e-9);
  EXPECT_NEAR(segments[1].start_m.y(), 0.8, 1e-9);
  EXPECT_NEAR(segments[1].end_m.y(), 0.8, 1e-9);
  // The right wall is seen from straight beside the robot (x = 0) to its last return
  // inside the security zone (x <= sqrt(1.5^2 - 0.8^2), one beam step short of it).
  expect_near_point(segments[0].start_m, {0.0, -0.8}, kEndpointTolerance_m);
  const Eigen::Vector2d* last_right = nullptr;
  for (const Eigen::Vector2d& p : points) {
    if (p.y() < 0.0) last_right = &p;
  }
  ASSERT_NE(last_right, nullptr);
  expect_near_point(segments[0].end_m, *last_right, kEndpointTolerance_m);
  EXPECT_LE(segments[0].end_m.x(), std::sqrt(1.5 * 1.5 - 0.64));
}

TEST(SplitAndMerge, NoisyWallIsStillOneSegmentWithAccurateEnds) {
  // 1 cm range noise, as a SICK LMS200 has; the fit must average it out.
  const harness::SegmentWorld world({{{1.0, -3.0}, {1.0, 3.0}}});
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto points = scan_points(world, 1.5, 0.01, seed);
    const auto segments = split_and_merge(points, SplitAndMergeOptions{});
    ASSERT_EQ(segments.size(), 1u) << "seed " << seed;
    // Truth: where the extreme beams kept (noise decides which reach inside 1.5 m) hit the
    // wall x = 1; the sensor sits at the robot centre, so a beam's hit is (1, y/x).
    const Eigen::Vector2d first_hit(1.0, points.front().y() / points.front().x());
    const Eigen::Vector2d last_hit(1.0, points.back().y() / points.back().x());
    expect_near_point(segments[0].start_m, first_hit, kEndpointTolerance_m);
    expect_near_point(segments[0].end_m, last_hit, kEndpointTolerance_m);
    EXPECT_GT(segments[0].length_m(), 2.0);  // nothing of the wall was split off
  }
}

TEST(SplitAndMerge, GapsSeparateSegmentsAndSmallClustersAreDropped) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 10; ++k) points.emplace_back(1.0, -1.0 + 0.02 * k);  // 10 points
  for (int k = 0; k < 3; ++k) points.emplace_back(1.0, 0.0 + 0.02 * k);    // 3: too few
  for (int k = 0; k < 10; ++k) points.emplace_back(1.0, 0.6 + 0.02 * k);   // 10 points
  const auto segments = split_and_merge(points, SplitAndMergeOptions{});
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_NEAR(segments[0].end_m.y(), -0.82, 1e-9);
  EXPECT_NEAR(segments[1].start_m.y(), 0.6, 1e-9);
}

TEST(SplitAndMerge, FewerThanTwoPointsGiveNothing) {
  EXPECT_TRUE(split_and_merge({}, SplitAndMergeOptions{}).empty());
  EXPECT_TRUE(split_and_merge({{1.0, 0.0}}, SplitAndMergeOptions{}).empty());
}

}  // namespace
}  // namespace formation
