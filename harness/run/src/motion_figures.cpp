#include "harness/run/motion_figures.h"

#include <cmath>

namespace harness {

std::vector<double> turn_reversals_per_minute(const RunResult& result, std::size_t robots, double deadband_radps) {
  std::vector<std::size_t> reversals(robots, 0);
  std::vector<int> last_sign(robots, 0);
  for (const TrajectorySample& s : result.trajectory) {
    const double w = s.actual.angular_radps;
    if (s.robot >= robots || std::abs(w) <= deadband_radps) continue;
    const int sign = w > 0.0 ? 1 : -1;
    if (last_sign[s.robot] != 0 && sign != last_sign[s.robot]) ++reversals[s.robot];
    last_sign[s.robot] = sign;
  }
  const double minutes = result.sim_time_s / 60.0;
  std::vector<double> per_minute(robots, 0.0);
  for (std::size_t k = 0; k < robots; ++k) per_minute[k] = minutes > 0.0 ? static_cast<double>(reversals[k]) / minutes : 0.0;
  return per_minute;
}

MotionShare motion_share(const RunResult& result) {
  constexpr double kStillSpeed_mps = 0.005;
  MotionShare share;
  if (result.trajectory.empty()) return share;
  std::size_t still = 0;
  double speed_sum = 0.0;
  for (const TrajectorySample& s : result.trajectory) {
    speed_sum += std::abs(s.actual.linear_mps);
    still += s.commanded.linear_mps == 0.0 && s.commanded.angular_radps == 0.0 &&
             std::abs(s.actual.linear_mps) < kStillSpeed_mps && std::abs(s.actual.angular_radps) < kStillSpeed_mps;
  }
  share.mean_speed_mps = speed_sum / static_cast<double>(result.trajectory.size());
  share.still_fraction = static_cast<double>(still) / static_cast<double>(result.trajectory.size());
  return share;
}

}  // namespace harness
