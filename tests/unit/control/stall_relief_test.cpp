// A follower held in place is relieved, or backs off when it is giving way; one moving or
// waiting its turn does neither.
#include "formation/control/stall_relief.h"

#include <gtest/gtest.h>

namespace formation {
namespace {

constexpr StallResponse kNone = StallResponse::kNone;
constexpr StallResponse kRelief = StallResponse::kRelief;
constexpr StallResponse kBackOff = StallResponse::kBackOff;

StallReliefOptions options() {
  StallReliefOptions o;
  o.stall_time_s = 20.0;
  o.stall_distance_m = 0.25;
  o.release_distance_m = 1.0;
  o.back_off = true;
  o.back_off_distance_m = 0.5;
  o.back_off_speed_mps = 0.1;
  return o;
}

// Still from t = 0: relieved on the first cycle after 20 s have passed, not before.
TEST(StallRelief, AFollowerStillForTheStallTimeIsRelieved) {
  StallRelief relief(options());
  for (int k = 0; k <= 200; ++k) {
    EXPECT_EQ(relief.update(0.1 * k, {1.0, 2.0}, false), kNone) << k;  // up to t = 20.0 s
  }
  EXPECT_EQ(relief.update(20.1, {1.0, 2.0}, false), kRelief);
  EXPECT_TRUE(relief.relieved());
  EXPECT_FALSE(relief.backing_off());
}

// Creeping 0.2 m (under the 0.25 m) in 20 s still counts as stalled; 0.25 m restarts the
// clock from where the follower then is.
TEST(StallRelief, ProgressUnderTheStallDistanceIsNoProgress) {
  StallRelief creeping(options());
  for (int k = 0; k <= 201; ++k) creeping.update(0.1 * k, {0.001 * k, 0.0}, false);
  EXPECT_TRUE(creeping.relieved());  // 0.201 m at t = 20.1 s

  StallRelief moving(options());
  for (int k = 0; k <= 201; ++k) moving.update(0.1 * k, {0.0125 * k, 0.0}, false);
  EXPECT_FALSE(moving.relieved());  // 0.25 m every 2 s
  // The clock restarted at t = 20.0 s, where it had moved 0.25 m since t = 18.0 s.
  EXPECT_EQ(moving.update(40.0, {2.5, 0.0}, false), kNone);
  EXPECT_EQ(moving.update(40.1, {2.5, 0.0}, false), kRelief);
}

// Waiting its turn at the give-way speed, 0.05 m/s, a follower passes 0.25 m every 5 s:
// no stall, however long it waits.
TEST(StallRelief, WaitingForTheFollowerBeforeIsNotAStall) {
  StallRelief waiting(options());
  for (int k = 0; k <= 600; ++k) EXPECT_EQ(waiting.update(0.1 * k, {0.005 * k, 0.0}, true), kNone) << k;
}

// With back-off off, giving way restarts the clock on every cycle: the clock starts once
// the follower no longer gives way.
TEST(StallRelief, WithoutBackOffGivingWayNeverStalls) {
  StallReliefOptions o = options();
  o.back_off = false;
  StallRelief relief(o);
  for (int k = 0; k <= 300; ++k) EXPECT_EQ(relief.update(0.1 * k, {0.0, 0.0}, true), kNone) << k;
  EXPECT_EQ(relief.update(50.0, {0.0, 0.0}, false), kNone);  // the clock starts at 30 s
  EXPECT_EQ(relief.update(50.1, {0.0, 0.0}, false), kRelief);
}

// Held in place while giving way for 20 s: it backs off, until it is 0.5 m from where it
// stalled; then a new stall takes the whole stall time again.
TEST(StallRelief, AFollowerStalledWhileGivingWayBacksOffHalfAMetre) {
  StallRelief relief(options());
  for (int k = 0; k <= 200; ++k) EXPECT_EQ(relief.update(0.1 * k, {3.0, 1.0}, true), kNone) << k;
  EXPECT_EQ(relief.update(20.1, {3.0, 1.0}, true), kBackOff);
  EXPECT_TRUE(relief.backing_off());
  EXPECT_EQ(relief.update(22.0, {2.8, 1.0}, true), kBackOff);
  EXPECT_EQ(relief.update(24.0, {2.61, 0.7}, true), kBackOff);  // 0.492 m from (3, 1)
  EXPECT_EQ(relief.update(25.0, {2.6, 0.6}, true), kNone);     // 0.566 m
  EXPECT_FALSE(relief.backing_off());
  EXPECT_EQ(relief.update(45.0, {2.6, 0.6}, true), kNone);  // the clock started at 25 s
  EXPECT_EQ(relief.update(45.1, {2.6, 0.6}, true), kBackOff);
}

// A back-off ends once the follower no longer gives way (the other has gone on), and when
// its way back is blocked; then the clock starts again, from that cycle.
TEST(StallRelief, ABackOffEndsWhenGivingWayEndsOrTheWayBackIsBlocked) {
  StallRelief relief(options());
  relief.update(0.0, {0.0, 0.0}, true);
  ASSERT_EQ(relief.update(20.5, {0.0, 0.0}, true), kBackOff);
  EXPECT_EQ(relief.update(21.0, {-0.1, 0.0}, false), kNone);
  EXPECT_EQ(relief.update(41.0, {-0.1, 0.0}, false), kNone);
  EXPECT_EQ(relief.update(41.1, {-0.1, 0.0}, false), kRelief);  // stalled, not giving way

  StallRelief blocked(options());
  blocked.update(0.0, {0.0, 0.0}, true);
  ASSERT_EQ(blocked.update(20.5, {0.0, 0.0}, true), kBackOff);
  blocked.stop_back_off(20.5, {0.0, 0.0});
  EXPECT_FALSE(blocked.backing_off());
  EXPECT_EQ(blocked.update(40.5, {0.0, 0.0}, true), kNone);
  EXPECT_EQ(blocked.update(40.6, {0.0, 0.0}, true), kBackOff);
}

// Relieved, then giving way: held there for the stall time while it gives way, it backs off
// (relief ends); giving way for less, or not at all, it stays relieved.
TEST(StallRelief, ARelievedFollowerHeldWhileGivingWayBacksOff) {
  StallRelief relief(options());
  relief.update(0.0, {0.0, 0.0}, false);
  ASSERT_EQ(relief.update(20.1, {0.0, 0.0}, false), kRelief);
  EXPECT_EQ(relief.update(25.0, {0.1, 0.0}, false), kRelief);
  EXPECT_EQ(relief.update(30.0, {0.1, 0.0}, true), kRelief);  // its giving-way clock starts
  EXPECT_EQ(relief.update(40.0, {0.1, 0.0}, false), kRelief);  // and starts again from here
  EXPECT_EQ(relief.update(45.0, {0.1, 0.0}, true), kRelief);
  EXPECT_EQ(relief.update(60.0, {0.2, 0.0}, true), kRelief);  // 20 s from 40 s
  EXPECT_EQ(relief.update(60.1, {0.2, 0.0}, true), kBackOff);
  EXPECT_FALSE(relief.relieved());
  EXPECT_TRUE(relief.backing_off());
}

// Each clock runs for one kind of waiting: giving way restarts the relief's clock, and
// no longer giving way the back-off's.
TEST(StallRelief, EachKindOfWaitingHasItsOwnClock) {
  StallRelief relief(options());
  relief.update(0.0, {0.0, 0.0}, false);
  EXPECT_EQ(relief.update(15.0, {0.0, 0.0}, true), kNone);
  EXPECT_EQ(relief.update(35.0, {0.0, 0.0}, false), kNone);  // 20 s from 15 s
  EXPECT_EQ(relief.update(35.1, {0.0, 0.0}, false), kRelief);

  StallRelief back_off(options());
  back_off.update(0.0, {0.0, 0.0}, true);
  EXPECT_EQ(back_off.update(15.0, {0.0, 0.0}, false), kNone);
  EXPECT_EQ(back_off.update(35.0, {0.0, 0.0}, true), kNone);
  EXPECT_EQ(back_off.update(35.1, {0.0, 0.0}, true), kBackOff);
}

// Relief holds, giving way or not, until the follower is 1 m from where it stalled; then
// a new stall takes the whole stall time again.
TEST(StallRelief, ReliefLastsUntilTheReleaseDistance) {
  StallRelief relief(options());
  relief.update(0.0, {0.0, 0.0}, false);
  ASSERT_EQ(relief.update(20.5, {0.1, 0.0}, false), kRelief);  // stalled at (0.1, 0)
  EXPECT_EQ(relief.update(30.0, {0.6, 0.0}, true), kRelief);
  EXPECT_EQ(relief.update(31.0, {1.09, 0.0}, false), kRelief);
  EXPECT_EQ(relief.update(32.0, {1.1, 0.0}, false), kNone);  // 1.0 m from (0.1, 0)
  EXPECT_FALSE(relief.relieved());
  EXPECT_EQ(relief.update(52.0, {1.1, 0.0}, false), kNone);
  EXPECT_EQ(relief.update(52.1, {1.1, 0.0}, false), kRelief);
}

// A clock going backwards restarts the anchor instead of counting negative time.
TEST(StallRelief, ATimeGoingBackRestartsTheClock) {
  StallRelief relief(options());
  relief.update(100.0, {0.0, 0.0}, false);
  EXPECT_EQ(relief.update(10.0, {0.0, 0.0}, false), kNone);
  EXPECT_EQ(relief.update(30.0, {0.0, 0.0}, false), kNone);
  EXPECT_EQ(relief.update(30.1, {0.0, 0.0}, false), kRelief);
}

}  // namespace
}  // namespace formation
