#include "formation/control/stall_relief.h"

namespace formation {

bool StallRelief::update(double now_s, const Eigen::Vector2d& p_m, bool giving_way) {
  if (relief_from_m_) {
    if ((p_m - *relief_from_m_).norm() < options_.release_distance_m) return true;
    relief_from_m_.reset();
    anchor_s_.reset();
  }
  if (!anchor_s_ || giving_way || (p_m - anchor_m_).norm() >= options_.stall_distance_m || now_s < *anchor_s_) {
    anchor_s_ = now_s;
    anchor_m_ = p_m;
    return false;
  }
  if (now_s - *anchor_s_ > options_.stall_time_s) {
    relief_from_m_ = p_m;
    return true;
  }
  return false;
}

}  // namespace formation
