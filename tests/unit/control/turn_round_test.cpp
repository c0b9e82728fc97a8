// A follower whose force stays behind it turns round towards it; one whose force swings
// behind now and then, or is small, or who gives way, does not.
#include "formation/control/turn_round.h"

#include <cmath>

#include <gtest/gtest.h>

namespace formation {
namespace {

constexpr double kMaxForce_N = 40.0;

TurnRoundOptions options() {
  TurnRoundOptions o;
  o.behind_deg = 135.0;
  o.after_s = 2.0;
  o.min_force_fraction = 0.1;  // 4 N of 40 N
  return o;
}

// 7 N at 170 degrees (behind, a little to the left): as it is for 2 s, then the whole 7 N
// to the left, and it stays to the left while the force swings to the right behind.
TEST(TurnRound, AForceBehindForTheWholeWaitTurnsTheRobotTheWayItWas) {
  TurnRound turn(options(), kMaxForce_N);
  const double a = 170.0 * M_PI / 180.0;
  const Eigen::Vector2d behind_left(7.0 * std::cos(a), 7.0 * std::sin(a));
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(turn.apply(behind_left, 0.25 * k, true), behind_left) << k;  // up to t = 1.75 s
    EXPECT_FALSE(turn.turning());
  }
  const Eigen::Vector2d turning = turn.apply(behind_left, 2.0, true);
  EXPECT_TRUE(turn.turning());
  EXPECT_NEAR(turning.x(), 0.0, 1e-12);
  EXPECT_NEAR(turning.y(), 7.0, 1e-12);
  const Eigen::Vector2d behind_right(behind_left.x(), -behind_left.y());
  EXPECT_NEAR(turn.apply(behind_right, 2.25, true).y(), 7.0, 1e-12);
  // Beside it (100 degrees to the right) it still turns left: the force is not yet ahead.
  const double b = -100.0 * M_PI / 180.0;
  EXPECT_NEAR(turn.apply({5.0 * std::cos(b), 5.0 * std::sin(b)}, 2.5, true).y(), 5.0, 1e-12);
  // Ahead of its side, the force drives as it is, and the turn is over.
  const Eigen::Vector2d ahead(1.0, -5.0);
  EXPECT_EQ(turn.apply(ahead, 2.75, true), ahead);
  EXPECT_FALSE(turn.turning());
}

// A force that leaves the back for one cycle restarts the wait; so does giving way.
// (Cycles of 0.25 s, whose times are exact in binary.)
TEST(TurnRound, AForceThatSwingsOutOfTheBackOrGivingWayRestartsTheWait) {
  const Eigen::Vector2d behind(-6.0, 0.5), beside(-1.0, 6.0);
  TurnRound swinging(options(), kMaxForce_N);
  for (int k = 0; k < 6; ++k) swinging.apply(behind, 0.25 * k, true);  // to t = 1.25 s
  swinging.apply(beside, 1.5, true);
  for (int k = 7; k < 15; ++k) EXPECT_EQ(swinging.apply(behind, 0.25 * k, true), behind) << k;  // 1.75-3.5 s
  EXPECT_NE(swinging.apply(behind, 3.75, true), behind);  // 2 s after t = 1.75 s

  TurnRound giving_way(options(), kMaxForce_N);
  for (int k = 0; k < 15; ++k) EXPECT_EQ(giving_way.apply(behind, 0.25 * k, k != 6), behind) << k;
  EXPECT_FALSE(giving_way.turning());
  EXPECT_GT(std::abs(giving_way.apply(behind, 3.75, true).y()), 0.0);  // 2 s after t = 1.75 s
  EXPECT_TRUE(giving_way.turning());
  EXPECT_EQ(giving_way.apply(behind, 4.0, false), behind);
  EXPECT_FALSE(giving_way.turning());
}

// Below a tenth of the largest total force, or straight behind under the bearing
// threshold's 135 degrees, nothing turns; off, nothing ever does.
TEST(TurnRound, SmallForcesForcesAtTheSideAndTheRuleOffTurnNothing) {
  TurnRound small(options(), kMaxForce_N);
  const Eigen::Vector2d weak(-3.9, 0.0);
  for (int k = 0; k < 40; ++k) EXPECT_EQ(small.apply(weak, 0.25 * k, true), weak);
  TurnRound side(options(), kMaxForce_N);
  const double a = 130.0 * M_PI / 180.0;
  const Eigen::Vector2d at_130(8.0 * std::cos(a), 8.0 * std::sin(a));
  for (int k = 0; k < 40; ++k) EXPECT_EQ(side.apply(at_130, 0.25 * k, true), at_130);
  TurnRoundOptions off = options();
  off.enabled = false;
  TurnRound disabled(off, kMaxForce_N);
  const Eigen::Vector2d behind(-10.0, 0.0);
  for (int k = 0; k < 40; ++k) EXPECT_EQ(disabled.apply(behind, 0.25 * k, true), behind);
}

// Straight behind (no side to it), the turn goes to the left.
TEST(TurnRound, StraightBehindTurnsLeft) {
  TurnRound turn(options(), kMaxForce_N);
  for (int k = 0; k <= 8; ++k) turn.apply({-5.0, 0.0}, 0.25 * k, true);  // to t = 2 s
  EXPECT_TRUE(turn.turning());
  EXPECT_NEAR(turn.apply({-5.0, 0.0}, 2.25, true).y(), 5.0, 1e-12);
}

}  // namespace
}  // namespace formation
