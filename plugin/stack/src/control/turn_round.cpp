#include "formation/control/turn_round.h"

#include <cmath>

#include "formation/common/angle.h"

namespace formation {

TurnRound::TurnRound(const TurnRoundOptions& options, double max_total_force_N)
    : options_(options),
      behind_rad_(deg_to_rad(options.behind_deg)),
      min_force_N_(options.min_force_fraction * max_total_force_N) {}

void TurnRound::stop() {
  behind_since_s_.reset();
  direction_ = 0;
}

Eigen::Vector2d TurnRound::apply(const Eigen::Vector2d& force_robot_N, double now_s, bool may_turn) {
  if (!options_.enabled || !may_turn) {
    stop();
    return force_robot_N;
  }
  const double bearing_rad = std::atan2(force_robot_N.y(), force_robot_N.x());
  const double magnitude_N = force_robot_N.norm();
  if (direction_ != 0) {
    if (std::abs(bearing_rad) < M_PI / 2.0 || !(magnitude_N > 0.0)) {
      stop();
      return force_robot_N;
    }
    return {0.0, direction_ * magnitude_N};
  }
  const bool behind = std::abs(bearing_rad) > behind_rad_ && magnitude_N >= min_force_N_;
  if (!behind) {
    behind_since_s_.reset();
    return force_robot_N;
  }
  if (!behind_since_s_ || now_s < *behind_since_s_) behind_since_s_ = now_s;
  if (now_s - *behind_since_s_ < options_.after_s) return force_robot_N;
  direction_ = force_robot_N.y() >= 0.0 ? 1 : -1;
  return {0.0, direction_ * magnitude_N};
}

}  // namespace formation
