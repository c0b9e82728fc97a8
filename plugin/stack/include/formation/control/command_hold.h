#pragma once

#include <array>
#include <cstddef>

namespace formation {

/// How long this cycle's command may stay on before the next cycle replaces it: the
/// control period, or, when the robot's cycles have lately come late or not at all (a
/// busy computer, a missed cycle), the longest interval between two of its recent cycles.
///
/// The safety governor stops the robot within what it knows of when the command goes on
/// for this long; with the nominal period alone, a missed cycle kept a command on twice as
/// long as its braking distance allowed. Intervals up to 1.5 periods count as the period
/// (a cycle's ordinary spread); those beyond count as they are, up to kMaxPeriods periods,
/// and are remembered for kWindow cycles. Late cycles come in runs, and the longest run
/// of the window is not the longest to come: with a fraction q of the window's intervals
/// late, j cycles missed in a row are taken to come with probability q^j, and the hold
/// lasts at least the j + 1 periods whose q^j is at most kExceedance.
class CommandHold {
 public:
  static constexpr std::size_t kWindow = 100;
  static constexpr double kMaxPeriods = 8.0;
  static constexpr double kExceedance = 1e-4;

  explicit CommandHold(double control_period_s) : period_s_(control_period_s) {}

  /// Records the interval since the robot's previous cycle [s], at every cycle after the
  /// first (a cycle that braked counts too).
  void record_interval(double interval_s);
  /// The hold [s]: at least the control period.
  double hold_s() const { return hold_s_; }

 private:
  double period_s_;
  std::array<double, kWindow> late_intervals_s_{};  // 0: an ordinary interval
  std::size_t next_ = 0;
  double hold_s_ = period_s_;
};

}  // namespace formation
