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
