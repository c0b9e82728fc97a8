// The braking limit's memory of returns a forward laser no longer shows.
#include "formation/control/recent_returns.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace formation {
namespace {

// A 180-degree scan of 181 one-degree beams, sensor 0.16 m ahead of the centre (the
// scenarios' laser), every reading `range_m`.
LaserScan forward_scan(double stamp_s, double range_m = 8.0) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.start_angle_rad = -M_PI / 2.0;
  scan.angle_increment_rad = M_PI / 180.0;
  scan.max_range_m = 8.0;
  scan.ranges_m.assign(181, range_m);
  scan.T_robot_sensor = Pose2{{0.16, 0.0}, 0.0};
  return scan;
}

std::vector<Eigen::Vector2d> unseen(const RecentReturns& memory, const LaserScan& scan, const Pose2& T_world_robot) {
  std::vector<Eigen::Vector2d> points;
  memory.append_unseen(scan, T_world_robot, &points);
  return points;
}

// A return seen ahead and left is, after a quarter turn to the right, behind the sensor's
// line on the robot's left: it is handed back where it now is in the robot frame.
TEST(RecentReturns, AReturnTheRobotTurnedAwayFromIsHandedBackInTheNewRobotFrame) {
  RecentReturns memory(3.0, 1.5);
  const Pose2 T_world_before{{1.0, 2.0}, 0.0};
  memory.record({{0.2, 0.27}}, T_world_before, 0.0, 0.0);
  const Pose2 T_world_after{{1.0, 2.0}, -M_PI / 2.0};
  const std::vector<Eigen::Vector2d> points = unseen(memory, forward_scan(1.0), T_world_after);
  ASSERT_EQ(points.size(), 1u);
  // World (1.2, 2.27); robot frame after: x = -0.27, y = 0.2.
  EXPECT_NEAR(points[0].x(), -0.27, 1e-12);
  EXPECT_NEAR(points[0].y(), 0.2, 1e-12);
}

// Where the current scan has a valid reading, the scan is the newer word; on a beam whose
// reading is invalid (NaN), the remembered return stands.
TEST(RecentReturns, AReturnInTheCurrentViewIsLeftToTheScanUnlessItsBeamIsInvalid) {
  RecentReturns memory(3.0, 1.5);
  const Pose2 T_world_robot{{0.0, 0.0}, 0.0};
  memory.record({{1.16, 0.0}}, T_world_robot, 0.0, 0.0);  // on the sensor's beam 90 (straight ahead)
  LaserScan scan = forward_scan(0.5);
  EXPECT_TRUE(unseen(memory, scan, T_world_robot).empty());
  scan.ranges_m[90] = 9.0;  // no echo: a valid reading that sees through where the return was
  EXPECT_TRUE(unseen(memory, scan, T_world_robot).empty());
  scan.ranges_m[90] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(unseen(memory, scan, T_world_robot).size(), 1u);
  scan.ranges_m.clear();  // a scan with no beams covers nothing
  EXPECT_EQ(unseen(memory, scan, T_world_robot).size(), 1u);
}

// A 270-degree laser (a Hokuyo's) sees beside and a little behind the sensor: a return there
// is the scan's, not the memory's, on either side and whichever way the beams run.
TEST(RecentReturns, AWideLaserCoversReturnsMoreThanHalfATurnPastItsFirstBeam) {
  for (const double direction : {1.0, -1.0}) {
    LaserScan scan = forward_scan(0.5);
    scan.ranges_m.assign(1081, 8.0);  // 0.25-degree beams over 270 degrees
    scan.angle_increment_rad = direction * M_PI / 720.0;
    scan.start_angle_rad = -direction * 0.75 * M_PI;
    for (const double bearing_rad : {-2.0, 2.0, 0.0}) {  // 115 degrees off the axis either side, and ahead
      RecentReturns memory(3.0, 1.5);
      const Pose2 T_world_robot{{0.0, 0.0}, 0.0};
      const Eigen::Vector2d p_robot = scan.T_robot_sensor.transform_point({std::cos(bearing_rad), std::sin(bearing_rad)});
      memory.record({p_robot}, T_world_robot, 0.0, 0.0);
      EXPECT_TRUE(unseen(memory, scan, T_world_robot).empty()) << "bearing " << bearing_rad << " direction " << direction;
    }
    // Behind the sensor, outside the 270 degrees, the memory still holds it.
    RecentReturns memory(3.0, 1.5);
    memory.record({scan.T_robot_sensor.transform_point({-1.0, 0.0})}, Pose2{}, 0.0, 0.0);
    EXPECT_EQ(unseen(memory, scan, Pose2{}).size(), 1u) << "direction " << direction;
  }
}

TEST(RecentReturns, ForgetsWhatIsOlderThanItsMemoryOrFartherThanItsRadius) {
  RecentReturns memory(3.0, 1.5);
  const Pose2 T_world_robot{{0.0, 0.0}, M_PI};  // facing away: every remembered return is unseen
  const LaserScan scan = forward_scan(3.0);
  memory.record({{0.3, 0.0}, {1.4, 0.0}}, Pose2{}, 0.0, 0.0);
  // The memory's clock runs while the robot moves: 0.2 m/s back and forth across 2 cm.
  double now_s = 0.0;
  const auto move_for = [&](double seconds) {
    for (const double end_s = now_s + seconds - 1e-9; now_s < end_s;) {
      now_s += 0.1;
      const double y_m = std::lround(now_s * 10.0) % 2 == 1 ? 0.02 : 0.0;
      memory.record({}, Pose2{{0.0, y_m}, 0.0}, now_s, now_s);
    }
  };
  move_for(2.9);
  EXPECT_EQ(unseen(memory, scan, T_world_robot).size(), 2u);  // younger than memory_s
  move_for(0.2);
  EXPECT_TRUE(unseen(memory, scan, T_world_robot).empty());
  // 0.2 m on (along world -x), the far return is 1.6 m away: beyond the radius.
  RecentReturns near(3.0, 1.5);
  near.record({{0.3, 0.0}, {1.4, 0.0}}, Pose2{}, 0.0, 0.0);
  const Pose2 T_world_moved{{-0.2, 0.0}, M_PI};
  EXPECT_EQ(unseen(near, scan, T_world_moved).size(), 1u);
  near.record({}, T_world_moved, 1.0, 1.0);
  EXPECT_EQ(near.size(), 1u);  // and it is forgotten at the next record
}

// A robot that stands, or turns on the spot, keeps what it saw however long it waits: the
// memory's clock does not run (a follower waiting at a funnel forgot the wall behind it
// after 3 s and turned into it).
TEST(RecentReturns, AStandingRobotForgetsNothing) {
  RecentReturns memory(3.0, 1.5);
  memory.record({{-0.4, 0.3}}, Pose2{}, 0.0, 0.0);
  for (int k = 1; k <= 600; ++k) memory.record({}, Pose2{{0.0, 0.0}, 0.01 * k}, 0.1 * k, 0.1 * k);  // turning, 60 s
  EXPECT_EQ(memory.size(), 1u);
  EXPECT_EQ(unseen(memory, forward_scan(60.0), Pose2{{0.0, 0.0}, 0.0}).size(), 1u);
}

// A wall seen scan after scan by a robot standing still is remembered once per 2 cm cell.
TEST(RecentReturns, KeepsOneReturnPerCellTheNewest) {
  RecentReturns memory(3.0, 1.5);
  std::vector<Eigen::Vector2d> wall;
  for (int i = 0; i <= 50; ++i) wall.push_back({0.5, -0.5 + 0.02 * i + 0.01});  // one per cell
  for (int k = 0; k < 20; ++k) memory.record(wall, Pose2{}, 0.1 * k, 0.1 * k);
  EXPECT_EQ(memory.size(), wall.size());
  const Pose2 facing_away{{0.0, 0.0}, M_PI};
  EXPECT_EQ(unseen(memory, forward_scan(4.95), facing_away).size(), wall.size());
  // Two returns in one cell: the later in beam order is kept.
  RecentReturns one_cell(3.0, 1.5);
  one_cell.record({{0.501, 0.001}, {0.519, 0.019}}, Pose2{}, 0.0, 0.0);
  const std::vector<Eigen::Vector2d> points = unseen(one_cell, forward_scan(0.0), facing_away);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x(), -0.519, 1e-12);
}

// A scan handed in again (no newer scan arrived) is not recorded again from the robot's
// newer pose, where its returns would land displaced by the robot's motion.
TEST(RecentReturns, ARepeatedScanIsNotRecordedAgain) {
  RecentReturns memory(3.0, 1.5);
  memory.record({{0.5, 0.0}}, Pose2{}, 1.0, 1.0);
  memory.record({{0.5, 0.0}}, Pose2{{0.3, 0.0}, 0.0}, 1.0, 1.1);
  EXPECT_EQ(memory.size(), 1u);
  memory.record({{0.5, 0.0}}, Pose2{{0.3, 0.0}, 0.0}, 1.2, 1.2);
  EXPECT_EQ(memory.size(), 2u);
}

// Cleared (its frame changed), the memory holds nothing, and the scan it last recorded may
// be recorded again, placed in the new frame.
TEST(RecentReturns, ClearedItForgetsEverythingAndTakesTheLastScanAgain) {
  RecentReturns memory(3.0, 1.5);
  memory.record({{0.5, 0.0}, {0.0, 0.5}}, Pose2{}, 1.0, 1.0);
  ASSERT_EQ(memory.size(), 2u);
  memory.clear();
  EXPECT_EQ(memory.size(), 0u);
  const Pose2 facing_away{{0.0, 0.0}, M_PI};
  EXPECT_TRUE(unseen(memory, forward_scan(1.0), facing_away).empty());
  memory.record({{0.5, 0.0}}, Pose2{{5.0, 0.0}, 0.0}, 1.0, 1.0);
  const std::vector<Eigen::Vector2d> points = unseen(memory, forward_scan(1.0), Pose2{{5.0, 0.0}, M_PI});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x(), -0.5, 1e-12);
}

TEST(RecentReturns, NoMemoryRemembersNothing) {
  RecentReturns memory(0.0, 1.5);
  memory.record({{0.5, 0.0}}, Pose2{}, 1.0, 1.0);
  EXPECT_EQ(memory.size(), 0u);
}

}  // namespace
}  // namespace formation
