#include "formation/control/stall_relief.h"

namespace formation {

bool StallRelief::stalled(Anchor* anchor, double now_s, const Eigen::Vector2d& p_m, bool runs) const {
  if (!runs || !anchor->s || (p_m - anchor->m).norm() >= options_.stall_distance_m || now_s < *anchor->s) {
    anchor->s = now_s;
    anchor->m = p_m;
    return false;
  }
  return now_s - *anchor->s > options_.stall_time_s;
}

void StallRelief::restart_clocks() {
  relief_anchor_.s.reset();
  back_off_anchor_.s.reset();
}

StallResponse StallRelief::update(double now_s, const Eigen::Vector2d& p_m, bool giving_way) {
  if (relief_from_m_) {
    if ((p_m - *relief_from_m_).norm() < options_.release_distance_m) {
      // Relieved and then giving way, it waits its turn: held there, it backs off.
      if (!stalled(&back_off_anchor_, now_s, p_m, giving_way && options_.back_off)) return StallResponse::kRelief;
      relief_from_m_.reset();
      back_off_from_m_ = p_m;
      return StallResponse::kBackOff;
    }
    relief_from_m_.reset();
    restart_clocks();
  }
  if (back_off_from_m_) {
    if (giving_way && (p_m - *back_off_from_m_).norm() < options_.back_off_distance_m) return StallResponse::kBackOff;
    back_off_from_m_.reset();
    restart_clocks();
  }
  const bool relief_due = stalled(&relief_anchor_, now_s, p_m, !giving_way);
  const bool back_off_due = stalled(&back_off_anchor_, now_s, p_m, giving_way && options_.back_off);
  if (relief_due) {
    relief_from_m_ = p_m;
    return StallResponse::kRelief;
  }
  if (back_off_due) {
    back_off_from_m_ = p_m;
    return StallResponse::kBackOff;
  }
  return StallResponse::kNone;
}

void StallRelief::stop_back_off(double now_s, const Eigen::Vector2d& p_m) {
  if (!back_off_from_m_) return;
  back_off_from_m_.reset();
  stalled(&relief_anchor_, now_s, p_m, false);  // a clock that does not run restarts here
  stalled(&back_off_anchor_, now_s, p_m, false);
}

}  // namespace formation
