// How long a command may stay on: the control period, or the longest recent late interval.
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

// A missed cycle (two periods between cycles) holds the next commands for two periods,
// as long as the window remembers it, and the longest late interval wins.
TEST(CommandHold, ALateCycleHoldsForItsIntervalWhileTheWindowRemembersIt) {
  CommandHold hold(kPeriod_s);
  hold.record_interval(0.6);
  EXPECT_DOUBLE_EQ(hold.hold_s(), 0.6);
  hold.record_interval(0.9);
  hold.record_interval(0.3);
  EXPECT_DOUBLE_EQ(hold.hold_s(), 0.9);
  for (std::size_t k = 0; k + 2 < CommandHold::kWindow; ++k) hold.record_interval(0.3);
  EXPECT_DOUBLE_EQ(hold.hold_s(), 0.9);  // the 0.9 s interval is still in the window
  hold.record_interval(0.3);
  EXPECT_EQ(hold.hold_s(), kPeriod_s);  // and now it is not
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
