// A scan given again, or late, is placed where its returns are relative to the robot now.
#include "formation/control/held_scan.h"

#include <cmath>
#include <optional>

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

TEST(HeldScan, ANewScanNoOlderThanThePoseIsUsedAsItIs) {
  HeldScan held;
  const LaserScan first = one_return_ahead(1.0, 1.0);
  EXPECT_EQ(&held.place(first, Pose2{}, 1.0), &first);
  // A different stamp is a different scan, wherever the robot is.
  const LaserScan second = one_return_ahead(2.0, 1.0);
  EXPECT_EQ(&held.place(second, Pose2{{5.0, 1.0}, 1.0}, 2.0), &second);
  EXPECT_FALSE(held.last_was_held());
  // A scan newer than the pose is not placed ahead of it.
  const LaserScan newer = one_return_ahead(3.0, 1.0);
  EXPECT_EQ(&held.place(newer, Pose2{{6.0, 1.0}, 1.0}, 2.5), &newer);
}

// The return 1.16 m ahead of the centre, seen from (2, 1) heading along x; the robot then
// drives 0.3 m on and turns a quarter turn left: the wall is 0.86 m ahead of where it was,
// which is now to its right.
TEST(HeldScan, AHeldScanIsPlacedByTheRobotsMotionSinceItWasFirstGiven) {
  HeldScan held;
  const LaserScan scan = one_return_ahead(1.0, 1.0);
  held.place(scan, Pose2{{2.0, 1.0}, 0.0}, 1.0);
  const Eigen::Vector2d driven = the_return(held.place(scan, Pose2{{2.3, 1.0}, 0.0}, 1.3));
  EXPECT_TRUE(held.last_was_held());
  EXPECT_NEAR(driven.x(), 0.86, 1e-12);
  EXPECT_NEAR(driven.y(), 0.0, 1e-12);
  const LaserScan& turned = held.place(scan, Pose2{{2.3, 1.0}, M_PI / 2.0}, 1.6);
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
  held.place(scan, Pose2{}, 1.0);
  held.forget();
  EXPECT_NEAR(the_return(held.place(scan, Pose2{{0.5, 0.0}, 0.0}, 1.5)).x(), 1.16, 1e-12);
  EXPECT_FALSE(held.last_was_held());  // nothing is known of it after forgetting
  // ... and from then on by the motion since that cycle.
  EXPECT_NEAR(the_return(held.place(scan, Pose2{{0.7, 0.0}, 0.0}, 1.8)).x(), 0.96, 1e-12);
}

// Poses at 1.0 s, (2, 1) heading 0, and 1.6 s, (2.6, 1) heading 0.6 rad. A scan stamped
// 1.3 s that comes only with the second pose was taken half way: from (2.3, 1) heading
// 0.3 rad, where its return 1.16 m ahead of the centre lies; it is placed there, as a new
// scan (counted once), and given again it stays there.
TEST(HeldScan, ALateScanIsPlacedAtThePoseOfItsStamp) {
  HeldScan held;
  held.place(one_return_ahead(1.0, 1.0), Pose2{{2.0, 1.0}, 0.0}, 1.0);
  const LaserScan late = one_return_ahead(1.3, 1.0);
  const Pose2 T_frame_now{{2.6, 1.0}, 0.6};
  const Eigen::Vector2d seen_frame_m = Pose2{{2.3, 1.0}, 0.3}.transform_point({1.16, 0.0});
  const Eigen::Vector2d expected_robot_m = T_frame_now.inverse_transform_point(seen_frame_m);
  const Eigen::Vector2d placed = the_return(held.place(late, T_frame_now, 1.6));
  EXPECT_FALSE(held.last_was_held());
  EXPECT_NEAR(placed.x(), expected_robot_m.x(), 1e-12);
  EXPECT_NEAR(placed.y(), expected_robot_m.y(), 1e-12);
  const Pose2 T_frame_later{{2.8, 1.1}, 0.7};
  const Eigen::Vector2d again = the_return(held.place(late, T_frame_later, 1.9));
  EXPECT_TRUE(held.last_was_held());
  EXPECT_NEAR((T_frame_later.transform_point(again) - seen_frame_m).norm(), 0.0, 1e-12);
}

// A scan older than every pose kept is placed at the oldest; poses older than 2 s before
// the newest are let go.
TEST(HeldScan, AScanOlderThanThePosesKeptIsPlacedAtTheOldest) {
  HeldScan held;
  for (int k = 0; k <= 30; ++k) held.place(one_return_ahead(0.1 * k, 1.0), Pose2{{0.1 * k, 0.0}, 0.0}, 0.1 * k);
  // Kept: 1.0 s (x = 1.0 m) on. A scan from 0.5 s is placed from there: 1.16 m ahead of
  // x = 1.0, seen from x = 3.0.
  const Eigen::Vector2d placed = the_return(held.place(one_return_ahead(0.5, 1.0), Pose2{{3.0, 0.0}, 0.0}, 3.0));
  EXPECT_NEAR(placed.x(), 1.0 + 1.16 - 3.0, 1e-9);
}

TEST(HeldScan, AScanWithoutAFiniteStampIsNeverTakenForAHeldOne) {
  HeldScan held;
  const LaserScan scan = one_return_ahead(std::nan(""), 1.0);
  held.place(scan, Pose2{}, 1.0);
  EXPECT_EQ(&held.place(scan, Pose2{{0.5, 0.0}, 0.0}, 1.5), &scan);
}

// A turn on the spot that reverses between two cycles: heading 0 at both, at +1 rad/s at the
// first and -1 rad/s at the second, 0.6 s later. Halfway, the cubic with those rates has the
// robot 0.6 (h10 * 1 + h11 * -1) = 0.6 (1/8 + 1/8) = 0.15 rad to the left, where a straight blend
// of the two headings says 0: a scan taken then, straight ahead 1.16 m from the centre, is
// placed 0.15 rad to the left of ahead now. Driving straight at a steady speed, the cubic is
// the straight blend.
TEST(HeldScan, ALateScanIsPlacedOnTheCubicOfTheReportedRates) {
  const auto placed_ahead = [](const std::optional<VelocityCommand>& first, const std::optional<VelocityCommand>& then,
                               const Pose2& T_then) {
    HeldScan held;
    held.place(one_return_ahead(1.0, 1.0), Pose2{}, 1.0, first);
    return the_return(held.place(one_return_ahead(1.3, 1.0), T_then, 1.6, then));
  };
  const Eigen::Vector2d turned = placed_ahead(VelocityCommand{0.0, 1.0}, VelocityCommand{0.0, -1.0}, Pose2{});
  EXPECT_NEAR(turned.x(), 1.16 * std::cos(0.15), 1e-12);
  EXPECT_NEAR(turned.y(), 1.16 * std::sin(0.15), 1e-12);
  const Eigen::Vector2d blended = placed_ahead(std::nullopt, std::nullopt, Pose2{});
  EXPECT_NEAR(blended.x(), 1.16, 1e-12);
  EXPECT_NEAR(blended.y(), 0.0, 1e-12);
  // 0.5 m/s for 0.6 s: the scan of 0.3 s ago was taken 0.15 m back.
  const Eigen::Vector2d driven = placed_ahead(VelocityCommand{0.5, 0.0}, VelocityCommand{0.5, 0.0}, Pose2{{0.3, 0.0}, 0.0});
  EXPECT_NEAR(driven.x(), 1.01, 1e-12);
  EXPECT_NEAR(driven.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace formation
