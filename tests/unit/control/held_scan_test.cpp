// A scan given again is placed where its returns are relative to the robot now.
#include "formation/control/held_scan.h"

#include <cmath>

#include <gtest/gtest.h>

#include "formation/environment/scan_points.h"

namespace formation {
namespace {

// A 180-degree scan of 181 one-degree beams, sensor 0.16 m ahead of the centre (the
// scenarios' laser), only the middle beam (straight ahead) returning, at `range_m`.
LaserScan one_return_ahead(double stamp_s, double range_m) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.start_angle_rad = -M_PI / 2.0;
  scan.angle_increment_rad = M_PI / 180.0;
  scan.max_range_m = 8.0;
  scan.ranges_m.assign(181, 8.0);
  scan.ranges_m[90] = range_m;
  scan.T_robot_sensor = Pose2{{0.16, 0.0}, 0.0};
  return scan;
}

// The one return of `scan` in the robot frame [m].
Eigen::Vector2d the_return(const LaserScan& scan) {
  ScanPoints points;
  extract_scan_points(scan, 10.0, &points);
  EXPECT_EQ(points.points_robot_m.size(), 1u);
  return points.points_robot_m.empty() ? Eigen::Vector2d::Constant(std::nan("")) : points.points_robot_m[0];
}

TEST(HeldScan, ANewScanIsUsedAsItIs) {
  HeldScan held;
  const LaserScan first = one_return_ahead(1.0, 1.0);
  EXPECT_EQ(&held.place(first, Pose2{}), &first);
  // A different stamp is a different scan, wherever the robot is, even an older stamp.
  const LaserScan second = one_return_ahead(2.0, 1.0);
  EXPECT_EQ(&held.place(second, Pose2{{5.0, 1.0}, 1.0}), &second);
  const LaserScan older = one_return_ahead(0.5, 1.0);
  EXPECT_EQ(&held.place(older, Pose2{{6.0, 1.0}, 1.0}), &older);
}

// The return 1.16 m ahead of the centre, seen from (2, 1) heading along x; the robot then
// drives 0.3 m on and turns a quarter turn left: the wall is 0.86 m ahead of where it was,
// which is now to its right.
TEST(HeldScan, AHeldScanIsPlacedByTheRobotsMotionSinceItWasFirstGiven) {
  HeldScan held;
  const LaserScan scan = one_return_ahead(1.0, 1.0);
  held.place(scan, Pose2{{2.0, 1.0}, 0.0});
  const Eigen::Vector2d driven = the_return(held.place(scan, Pose2{{2.3, 1.0}, 0.0}));
  EXPECT_NEAR(driven.x(), 0.86, 1e-12);
  EXPECT_NEAR(driven.y(), 0.0, 1e-12);
  const LaserScan& turned = held.place(scan, Pose2{{2.3, 1.0}, M_PI / 2.0});
  EXPECT_NE(&turned, &scan);
  const Eigen::Vector2d p = the_return(turned);
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), -0.86, 1e-12);
  // The readings are the scan's; only the sensor's pose moved.
  EXPECT_EQ(turned.ranges_m, scan.ranges_m);
  EXPECT_EQ(turned.stamp_s, scan.stamp_s);
  EXPECT_NEAR(turned.T_robot_sensor.translation_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(turned.T_robot_sensor.translation_m.y(), 0.14, 1e-12);
  EXPECT_NEAR(turned.T_robot_sensor.heading_rad, -M_PI / 2.0, 1e-12);
}

TEST(HeldScan, AfterForgettingAHeldScanIsPlacedFromThePoseOfThatCycle) {
  HeldScan held;
  const LaserScan scan = one_return_ahead(1.0, 1.0);
  held.place(scan, Pose2{});
  held.forget();
  EXPECT_EQ(&held.place(scan, Pose2{{0.5, 0.0}, 0.0}), &scan);
  // ... and from then on by the motion since that cycle.
  EXPECT_NEAR(the_return(held.place(scan, Pose2{{0.7, 0.0}, 0.0})).x(), 0.96, 1e-12);
}

TEST(HeldScan, AScanWithoutAFiniteStampIsNeverTakenForAHeldOne) {
  HeldScan held;
  const LaserScan scan = one_return_ahead(std::nan(""), 1.0);
  held.place(scan, Pose2{});
  EXPECT_EQ(&held.place(scan, Pose2{{0.5, 0.0}, 0.0}), &scan);
}

}  // namespace
}  // namespace formation
