// How long a command may stay on: the control period, the longest recent late interval, or
// the run of missed cycles the recent rate of late ones makes likely.
#include "formation/control/command_hold.h"

#include <limits>

#include <gtest/gtest.h>

namespace formation {
namespace {

constexpr double kPeriod_s = 0.3;

TEST(CommandHold, OrdinaryIntervalsHoldForExactlyThePeriod) {
  CommandHold hold(kPeriod_s);
  EXPECT_EQ(hold.hold_s(), kPeriod_s);
  // A cycle's ordinary spread, up to 1.5 periods, and a repeated stamp are the period.
  for (const double interval_s : {0.3, 0.29999999999999, 0.30000000000001, 0.2, 0.44, 0.0}) {
    hold.record_interval(interval_s);
    EXPECT_EQ(hold.hold_s(), kPeriod_s) << interval_s;
  }
}

// One late interval in the window of 100: late cycles come at q = 0.01, two missed in a row
// at q^2 = 1e-4 (kExceedance), so the commands are held for three periods; a longer late
// interval counts as it is. Once the window forgets it, the period again.
TEST(CommandHold, ALateCycleHoldsForTheRunOfMissedCyclesItsRateMakesLikely) {
  CommandHold hold(kPeriod_s);
  hold.record_interval(0.6);
  EXPECT_DOUBLE_EQ(hold.hold_s(), 3.0 * kPeriod_s);
  for (std::size_t k = 0; k + 1 < CommandHold::kWindow; ++k) hold.record_interval(0.3);
  EXPECT_DOUBLE_EQ(hold.hold_s(), 3.0 * kPeriod_s);  // still in the window
  hold.record_interval(0.3);
  EXPECT_EQ(hold.hold_s(), kPeriod_s);  // and now it is not
  hold.record_interval(1.05);
  EXPECT_DOUBLE_EQ(hold.hold_s(), 1.05);
}

// q = 0.02 to 0.04: q^3 <= 1e-4 < q^2, four periods; from q = 0.05 (q^4 = 6e-6, q^3 > 1e-4)
// five; every interval late, the most a hold counts.
TEST(CommandHold, MoreLateCyclesHoldLongerUpToTheMaximum) {
  CommandHold hold(kPeriod_s);
  const double expected_periods[] = {3.0, 4.0, 4.0, 4.0, 5.0, 5.0, 5.0};
  for (const double periods : expected_periods) {
    hold.record_interval(0.6);
    EXPECT_DOUBLE_EQ(hold.hold_s(), periods * kPeriod_s);
  }
  for (std::size_t k = 0; k < CommandHold::kWindow; ++k) hold.record_interval(0.6);  // every one late
  EXPECT_DOUBLE_EQ(hold.hold_s(), CommandHold::kMaxPeriods * kPeriod_s);
}

TEST(CommandHold, AnIntervalCountsUpToItsMaximumAndANonFiniteOneNotAtAll) {
  CommandHold hold(kPeriod_s);
  hold.record_interval(60.0);  // a robot paused for a minute
  EXPECT_DOUBLE_EQ(hold.hold_s(), CommandHold::kMaxPeriods * kPeriod_s);
  CommandHold other(kPeriod_s);
  other.record_interval(std::numeric_limits<double>::quiet_NaN());
  other.record_interval(std::numeric_limits<double>::infinity());
  EXPECT_EQ(other.hold_s(), kPeriod_s);
}

}  // namespace
}  // namespace formation
