// Readings that are not returns, and returns beyond the security distance, are dropped.
#include "formation/environment/scan_points.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace formation {
namespace {

LaserScan five_beam_scan(std::vector<double> ranges) {
  LaserScan scan;
  scan.start_angle_rad = -M_PI / 2.0;
  scan.angle_increment_rad = M_PI / 4.0;
  scan.min_range_m = 0.1;
  scan.max_range_m = 8.0;
  scan.ranges_m = std::move(ranges);
  return scan;
}

TEST(ScanPoints, InvalidReadingsAreIgnored) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ScanPoints points;
  // NaN, +inf, negative, below min range, at max range (no echo): all dropped; -inf too.
  extract_scan_points(five_beam_scan({nan, inf, -0.5, 0.05, 8.0}), 10.0, &points);
  EXPECT_TRUE(points.points_robot_m.empty());
  EXPECT_EQ(points.invalid_readings, 5u);
  extract_scan_points(five_beam_scan({-inf, 1.0, 1.0, 1.0, 1.0}), 10.0, &points);
  EXPECT_EQ(points.points_robot_m.size(), 4u);
  EXPECT_EQ(points.invalid_readings, 1u);
}

TEST(ScanPoints, NonFiniteAnglesOrSensorPoseGiveNoPoints) {
  LaserScan scan = five_beam_scan({1.0, 1.0, 1.0, 1.0, 1.0});
  scan.angle_increment_rad = std::numeric_limits<double>::quiet_NaN();
  ScanPoints points;
  extract_scan_points(scan, 10.0, &points);
  EXPECT_TRUE(points.points_robot_m.empty());
  EXPECT_EQ(points.invalid_readings, 5u);
  scan = five_beam_scan({1.0, 1.0, 1.0, 1.0, 1.0});
  scan.T_robot_sensor.heading_rad = std::numeric_limits<double>::infinity();
  extract_scan_points(scan, 10.0, &points);
  EXPECT_TRUE(points.points_robot_m.empty());
}

TEST(ScanPoints, ReturnsBeyondTheSecurityDistanceAreDropped) {
  ScanPoints points;
  extract_scan_points(five_beam_scan({0.5, 1.4, 1.6, 3.0, 1.0}), 1.5, &points);
  ASSERT_EQ(points.points_robot_m.size(), 3u);
  EXPECT_EQ(points.beyond_security_distance, 2u);
  EXPECT_EQ(points.beam_indices, (std::vector<std::size_t>{0, 1, 4}));
}

TEST(ScanPoints, PointsAreInTheRobotFrame) {
  LaserScan scan = five_beam_scan({1.0, 1.0, 1.0, 1.0, 1.0});
  scan.T_robot_sensor = Pose2{{0.2, 0.1}, M_PI / 2.0};  // sensor turned to look left
  ScanPoints points;
  extract_scan_points(scan, 10.0, &points);
  // Beam 2 looks along the sensor's x axis, which is the robot's +y.
  EXPECT_NEAR(points.points_robot_m[2].x(), 0.2, 1e-12);
  EXPECT_NEAR(points.points_robot_m[2].y(), 1.1, 1e-12);
}

TEST(ScanPoints, SecurityDistanceIsMeasuredFromTheRobotCentre) {
  LaserScan scan = five_beam_scan({1.0, 1.0, 1.0, 1.0, 1.0});
  scan.T_robot_sensor.translation_m = {0.5, 0.0};
  ScanPoints points;
  extract_scan_points(scan, 1.2, &points);
  // All returns are 1 m from the sensor. Beams 0 and 4 (sideways) land 1.118 m from the
  // centre; beams 1-3 reach forward, 1.40 m and 1.5 m from it: beyond 1.2 m.
  EXPECT_EQ(points.beam_indices, (std::vector<std::size_t>{0, 4}));
}

}  // namespace
}  // namespace formation
