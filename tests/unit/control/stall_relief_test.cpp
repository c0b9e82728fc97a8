// A follower held in place is relieved; one moving or waiting its turn is not.
#include "formation/control/stall_relief.h"

#include <gtest/gtest.h>

namespace formation {
namespace {

StallReliefOptions options() {
  StallReliefOptions o;
  o.stall_time_s = 20.0;
  o.stall_distance_m = 0.25;
  o.release_distance_m = 1.0;
  return o;
}

// Still from t = 0: relieved on the first cycle after 20 s have passed, not before.
TEST(StallRelief, AFollowerStillForTheStallTimeIsRelieved) {
  StallRelief relief(options());
  for (int k = 0; k <= 200; ++k) {
    EXPECT_FALSE(relief.update(0.1 * k, {1.0, 2.0}, false)) << k;  // up to t = 20.0 s
  }
  EXPECT_TRUE(relief.update(20.1, {1.0, 2.0}, false));
  EXPECT_TRUE(relief.active());
}

// Creeping 0.2 m (under the 0.25 m) in 20 s still counts as stalled; 0.25 m restarts the
// clock from where the follower then is.
TEST(StallRelief, ProgressUnderTheStallDistanceIsNoProgress) {
  StallRelief creeping(options());
  for (int k = 0; k <= 201; ++k) creeping.update(0.1 * k, {0.001 * k, 0.0}, false);
  EXPECT_TRUE(creeping.active());  // 0.201 m at t = 20.1 s

  StallRelief moving(options());
  for (int k = 0; k <= 201; ++k) moving.update(0.1 * k, {0.0125 * k, 0.0}, false);
  EXPECT_FALSE(moving.active());  // 0.25 m every 2 s
  // The clock restarted at t = 20.0 s, where it had moved 0.25 m since t = 18.0 s.
  EXPECT_FALSE(moving.update(40.0, {2.5, 0.0}, false));
  EXPECT_TRUE(moving.update(40.1, {2.5, 0.0}, false));
}

// Giving way is waiting, not being stuck: the clock starts again once it stops.
TEST(StallRelief, WaitingForTheFollowerBeforeIsNotAStall) {
  StallRelief relief(options());
  for (int k = 0; k <= 300; ++k) EXPECT_FALSE(relief.update(0.1 * k, {0.0, 0.0}, true)) << k;
  EXPECT_FALSE(relief.update(50.0, {0.0, 0.0}, false));  // the clock starts at 30 s
  EXPECT_TRUE(relief.update(50.1, {0.0, 0.0}, false));
}

// Relief holds, giving way or not, until the follower is 1 m from where it stalled; then
// a new stall takes the whole stall time again.
TEST(StallRelief, ReliefLastsUntilTheReleaseDistance) {
  StallRelief relief(options());
  relief.update(0.0, {0.0, 0.0}, false);
  ASSERT_TRUE(relief.update(20.5, {0.1, 0.0}, false));  // stalled at (0.1, 0)
  EXPECT_TRUE(relief.update(30.0, {0.6, 0.0}, true));
  EXPECT_TRUE(relief.update(31.0, {1.09, 0.0}, false));
  EXPECT_FALSE(relief.update(32.0, {1.1, 0.0}, false));  // 1.0 m from (0.1, 0)
  EXPECT_FALSE(relief.active());
  EXPECT_FALSE(relief.update(52.0, {1.1, 0.0}, false));
  EXPECT_TRUE(relief.update(52.1, {1.1, 0.0}, false));
}

// A clock going backwards restarts the anchor instead of counting negative time.
TEST(StallRelief, ATimeGoingBackRestartsTheClock) {
  StallRelief relief(options());
  relief.update(100.0, {0.0, 0.0}, false);
  EXPECT_FALSE(relief.update(10.0, {0.0, 0.0}, false));
  EXPECT_FALSE(relief.update(30.0, {0.0, 0.0}, false));
  EXPECT_TRUE(relief.update(30.1, {0.0, 0.0}, false));
}

}  // namespace
}  // namespace formation
