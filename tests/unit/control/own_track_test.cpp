// The ground a robot's footprint has lately covered, and how far back it may drive on it.
#include "formation/control/own_track.h"

#include <cmath>

#include <gtest/gtest.h>

namespace formation {
namespace {

constexpr double kStep_m = 0.02;
const Footprint kPioneer{0.51, 0.50};

// Drives straight along the memory frame's x axis from x = 0 to `to_m` in 1 cm steps.
void drive_straight(OwnTrack* track, double to_m) {
  const int steps = static_cast<int>(std::lround(to_m / 0.01));
  for (int k = 0; k <= steps; ++k) track->record(Pose2{{0.01 * k, 0.0}, 0.0});
}

// After a straight metre, the robot may back up the whole metre, and no more: behind its
// first footprint lies ground it never covered.
TEST(OwnTrack, AfterAStraightMetreTheWholeMetreBackIsFree) {
  OwnTrack track(300, 0.02, 2.0 * M_PI / 180.0);
  drive_straight(&track, 1.0);
  const Pose2 T_memory_robot{{1.0, 0.0}, 0.0};
  EXPECT_NEAR(track.free_distance_back_m(T_memory_robot, kPioneer, 0.5, kStep_m), 0.5, 1e-9);
  EXPECT_NEAR(track.free_distance_back_m(T_memory_robot, kPioneer, 2.0, kStep_m), 1.0, kStep_m);
  EXPECT_LE(track.free_distance_back_m(T_memory_robot, kPioneer, 2.0, kStep_m), 1.0 + 1e-9);
}

// A robot that has only turned on the spot has covered nothing behind its rear corners
// (their circle, 0.357 m, is inside the rear edge's 2 cm back): it may not back up.
TEST(OwnTrack, TurningOnTheSpotCoversNothingBehind) {
  OwnTrack track(300, 0.02, 2.0 * M_PI / 180.0);
  for (int k = 0; k <= 180; ++k) track.record(Pose2{{2.0, 3.0}, M_PI / 180.0 * k});
  EXPECT_EQ(track.free_distance_back_m(Pose2{{2.0, 3.0}, M_PI}, kPioneer, 0.5, kStep_m), 0.0);
}

// Turned a quarter turn at the end of its straight track, its back faces ground beside the
// track: none of it is free.
TEST(OwnTrack, BackingOffTheTracksSideIsNotFree) {
  OwnTrack track(300, 0.02, 2.0 * M_PI / 180.0);
  drive_straight(&track, 1.0);
  for (int k = 0; k <= 90; ++k) track.record(Pose2{{1.0, 0.0}, M_PI / 180.0 * k});
  EXPECT_EQ(track.free_distance_back_m(Pose2{{1.0, 0.0}, M_PI / 2.0}, kPioneer, 0.5, kStep_m), 0.0);
  // Turned back, the track behind is free again.
  EXPECT_NEAR(track.free_distance_back_m(Pose2{{1.0, 0.0}, 0.0}, kPioneer, 0.5, kStep_m), 0.5, 1e-9);
}

// Along a left arc of 0.6 m radius, a pose kept every centimetre: straight back, the rear
// edge's outer corner leaves the arc's swept ground (at once), while back along the arc through where
// the robot was half a metre ago (its curvature from that point, as the back-off takes it)
// the whole half metre is on the track; the arc the other way leaves it at once.
TEST(OwnTrack, BackAlongTheArcToWhereItWasStaysOnACurvedTrack) {
  constexpr double kRadius_m = 0.6;
  OwnTrack track(300, 0.005, 2.0 * M_PI / 180.0);
  Pose2 T_memory_robot;
  for (int k = 0; k <= 150; ++k) {
    const double a = 0.01 * k / kRadius_m;
    T_memory_robot = Pose2{{kRadius_m * std::sin(a), kRadius_m * (1.0 - std::cos(a))}, a};
    track.record(T_memory_robot);
  }
  const double straight_m = track.free_distance_back_m(T_memory_robot, kPioneer, 0.5, kStep_m);
  EXPECT_EQ(straight_m, 0.0);

  const std::optional<Eigen::Vector2d> way_back_robot_m = track.way_back_robot_m(T_memory_robot, 0.5);
  ASSERT_TRUE(way_back_robot_m.has_value());
  EXPECT_GE(way_back_robot_m->norm(), 0.5);
  EXPECT_LT(way_back_robot_m->norm(), 0.51);  // the newest pose that far: 1 cm steps
  EXPECT_LT(way_back_robot_m->x(), 0.0);
  const double curvature_per_m = 2.0 * way_back_robot_m->y() / way_back_robot_m->squaredNorm();
  EXPECT_NEAR(curvature_per_m, 1.0 / kRadius_m, 1e-9);  // a point on the circle: its own
  EXPECT_NEAR(track.free_distance_back_m(T_memory_robot, kPioneer, 0.5, kStep_m, curvature_per_m), 0.5, 1e-9);
  EXPECT_LT(track.free_distance_back_m(T_memory_robot, kPioneer, 0.5, kStep_m, -curvature_per_m), kStep_m);

  // On a straight track the nearly straight arc takes the whole outline and the whole
  // half metre; a tight one does not; no pose is farther than the track is long.
  OwnTrack straight(300, 0.02, 2.0 * M_PI / 180.0);
  drive_straight(&straight, 1.0);
  EXPECT_NEAR(straight.free_distance_back_m(Pose2{{1.0, 0.0}, 0.0}, kPioneer, 0.5, kStep_m, 1e-9), 0.5, 1e-9);
  EXPECT_LT(straight.free_distance_back_m(Pose2{{1.0, 0.0}, 0.0}, kPioneer, 0.5, kStep_m, 2.0), 0.15);
  EXPECT_FALSE(straight.way_back_robot_m(Pose2{{1.0, 0.0}, 0.0}, 1.5).has_value());
}

// Poses closer than the spacing to the last kept one are not kept, and only the newest
// `capacity` are: at a 1.5 cm spacing, 1 cm steps keep a pose every 2 cm, and ten of
// them reach 0.18 m back.
TEST(OwnTrack, KeepsTheNewestPosesAtTheSpacing) {
  OwnTrack track(10, 0.015, 2.0 * M_PI / 180.0);
  drive_straight(&track, 1.0);
  EXPECT_EQ(track.size(), 10u);
  EXPECT_NEAR(track.free_distance_back_m(Pose2{{1.0, 0.0}, 0.0}, kPioneer, 0.5, kStep_m), 0.18, kStep_m);

  OwnTrack dense(300, 0.02, 2.0 * M_PI / 180.0);
  for (int k = 0; k < 100; ++k) dense.record(Pose2{{0.0001 * k, 0.0}, 0.0001 * k});
  EXPECT_EQ(dense.size(), 1u);  // 1 cm and 0.57 degrees in all
}

// Forgotten, the track holds nothing: no way back.
TEST(OwnTrack, ClearedItHoldsNoWayBack) {
  OwnTrack track(300, 0.02, 2.0 * M_PI / 180.0);
  drive_straight(&track, 1.0);
  track.clear();
  EXPECT_EQ(track.size(), 0u);
  EXPECT_EQ(track.free_distance_back_m(Pose2{{1.0, 0.0}, 0.0}, kPioneer, 0.5, kStep_m), 0.0);
}

}  // namespace
}  // namespace formation
