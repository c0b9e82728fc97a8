// The way to rest under one command, as the base follows it: latency, hold, stop, lag.
#include "formation/control/stopping_sweep.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace formation {
namespace {

constexpr double kMargin_m = 0.01;

std::vector<Eigen::Vector2d> wall_across(double x_m) {
  std::vector<Eigen::Vector2d> points;
  for (double y = -1.0; y <= 1.0; y += 0.02) points.emplace_back(x_m, y);
  return points;
}

// Straight on at a steady v0 = 0.5 m/s: on for the latency (0.1 s) and the hold (0.3 s),
// then a stop whose target comes down at a = 0.5 m/s^2, which the first-order lag follows
// tau v0 later in all: v0 (L + T) + v0^2 / (2 a) + tau v0 = 0.2 + 0.25 + 0.075 = 0.525 m
// (the dead band ends it up to 2.5 mm early). A wall beyond that and the margin is clear.
TEST(StoppingSweep, AStraightStopTakesTheLatencyTheHoldTheBrakingAndTheLag) {
  const RobotModel robot;
  const StoppingSweep sweep(robot);
  const double front_m = 0.5 * robot.footprint.length_m;
  const VelocityCommand steady{0.5, 0.0};
  EXPECT_TRUE(sweep.clear(wall_across(front_m + 0.525 + kMargin_m + 0.01), steady, steady, steady, 0.1, 0.3, kMargin_m));
  EXPECT_FALSE(sweep.clear(wall_across(front_m + 0.525 + kMargin_m - 0.01), steady, steady, steady, 0.1, 0.3, kMargin_m));
  // Without the lag, the stop is v0 tau = 0.075 m shorter.
  RobotModel quick = robot;
  quick.actuator_time_constant_s = 1e-6;
  EXPECT_TRUE(StoppingSweep(quick).clear(wall_across(front_m + 0.45 + kMargin_m + 0.01), steady, steady, steady, 0.1,
                                         0.3, kMargin_m));
}

// Points out of the way's reach change no verdict, however many: the straight stop
// above with a ring of 600 points 2 to 4 m round the robot, and the wall's one point
// in the way kept among them.
TEST(StoppingSweep, PointsOutOfTheWaysReachChangeNothing) {
  const RobotModel robot;
  const StoppingSweep sweep(robot);
  const double front_m = 0.5 * robot.footprint.length_m;
  const VelocityCommand steady{0.5, 0.0};
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 600; ++k) {
    const double a = 2.0 * M_PI * k / 600.0, r = 2.0 + 2.0 * (k % 7) / 6.0;
    ring.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  EXPECT_TRUE(sweep.clear(ring, steady, steady, steady, 0.1, 0.3, kMargin_m));
  for (const double beyond_m : {0.01, -0.01}) {
    std::vector<Eigen::Vector2d> points = ring;
    points.insert(points.begin() + 300, Eigen::Vector2d(front_m + 0.525 + kMargin_m + beyond_m, 0.0));
    EXPECT_EQ(sweep.clear(points, steady, steady, steady, 0.1, 0.3, kMargin_m), beyond_m > 0.0) << beyond_m;
  }
}

// The command may take over at once, not only after the whole latency, and is replaced only
// the latency after its hold: a base going at a steady 0.5 m/s whose previous command was a
// stop, sent 0.5 m/s with 0.2 s of latency and a 0.3 s hold, may keep 0.5 m/s for 0.5 s,
// then stop: 0.5 * 0.5 + 0.25 + 0.075 = 0.575 m (the straight stop above, L + T = 0.5 s).
TEST(StoppingSweep, TheCommandMayTakeOverAtOnceAndGoOnForTheLatencyAfterItsHold) {
  const RobotModel robot;
  const StoppingSweep sweep(robot);
  const double front_m = 0.5 * robot.footprint.length_m;
  const VelocityCommand steady{0.5, 0.0}, rest{0.0, 0.0};
  EXPECT_TRUE(sweep.clear(wall_across(front_m + 0.575 + kMargin_m + 0.01), steady, rest, steady, 0.2, 0.3, kMargin_m));
  EXPECT_FALSE(sweep.clear(wall_across(front_m + 0.575 + kMargin_m - 0.01), steady, rest, steady, 0.2, 0.3, kMargin_m));
}

// A wall ahead and to the left: a robot that drives straight from rest passes it, but one
// whose base is still turning left at 1.5 rad/s (the lag and the acceleration limit keep the
// turn up for 0.75 s) carries its drive into it.
TEST(StoppingSweep, ATurnTheBaseStillMakesIsCarriedIntoTheDrive) {
  const RobotModel robot;
  const StoppingSweep sweep(robot);
  std::vector<Eigen::Vector2d> wall;
  for (double x = 0.1; x <= 1.5; x += 0.02) wall.emplace_back(x, 0.4);
  const VelocityCommand drive{0.4, 0.0};
  EXPECT_TRUE(sweep.clear(wall, {0.0, 0.0}, {0.0, 0.0}, drive, 0.0, 0.3, kMargin_m));
  EXPECT_FALSE(sweep.clear(wall, {0.0, 1.5}, {0.0, 1.5}, drive, 0.0, 0.3, kMargin_m));
}

// A wall 5 mm beside the robot, along its way: closer than the margin already, it counts from
// there, so driving along it is clear and turning towards it is not. A point under the
// footprint leaves the answer to the other limits.
TEST(StoppingSweep, ACloseWallCountsFromItsClearanceAndAPointUnderTheFootprintNotAtAll) {
  const RobotModel robot;
  const StoppingSweep sweep(robot);
  std::vector<Eigen::Vector2d> wall;
  const double beside_m = 0.5 * robot.footprint.width_m + 0.005;
  for (double x = -0.5; x <= 2.0; x += 0.02) wall.emplace_back(x, beside_m);
  EXPECT_TRUE(sweep.clear(wall, {0.3, 0.0}, {0.3, 0.0}, {0.3, 0.0}, 0.0, 0.3, kMargin_m));
  EXPECT_FALSE(sweep.clear(wall, {0.3, 0.0}, {0.3, 0.0}, {0.3, 0.3}, 0.0, 0.3, kMargin_m));
  EXPECT_TRUE(sweep.clear({{0.0, 0.0}}, {0.5, 0.0}, {0.5, 0.0}, {0.5, 0.0}, 0.0, 0.3, kMargin_m));
}

}  // namespace
}  // namespace formation
