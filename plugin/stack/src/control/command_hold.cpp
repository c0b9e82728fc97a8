#include "formation/control/command_hold.h"

#include <algorithm>
#include <cmath>

namespace formation {

void CommandHold::record_interval(double interval_s) {
  const bool late = std::isfinite(interval_s) && interval_s > 1.5 * period_s_;
  late_intervals_s_[next_] = late ? std::min(interval_s, kMaxPeriods * period_s_) : 0.0;
  next_ = (next_ + 1) % kWindow;
  hold_s_ = std::max(period_s_, *std::max_element(late_intervals_s_.begin(), late_intervals_s_.end()));
}

}  // namespace formation
