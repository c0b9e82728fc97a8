#include "formation/control/command_hold.h"

#include <algorithm>
#include <cmath>

namespace formation {

void CommandHold::record_interval(double interval_s) {
  const bool late = std::isfinite(interval_s) && interval_s > 1.5 * period_s_;
  late_intervals_s_[next_] = late ? std::min(interval_s, kMaxPeriods * period_s_) : 0.0;
  next_ = (next_ + 1) % kWindow;
  hold_s_ = std::max(period_s_, *std::max_element(late_intervals_s_.begin(), late_intervals_s_.end()));
  const auto late_count = std::count_if(late_intervals_s_.begin(), late_intervals_s_.end(), [](double s) { return s > 0.0; });
  if (late_count > 0) {
    // q^j <= kExceedance for the fewest cycles j missed in a row, q the window's late fraction.
    const double q = static_cast<double>(late_count) / kWindow;
    const double missed_in_a_row = q < 1.0 ? std::ceil(std::log(kExceedance) / std::log(q)) : kMaxPeriods;
    hold_s_ = std::max(hold_s_, std::min(missed_in_a_row + 1.0, kMaxPeriods) * period_s_);
  }
}

}  // namespace formation
