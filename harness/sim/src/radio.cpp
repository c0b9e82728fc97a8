#include "harness/sim/radio.h"

namespace harness {

Radio::Radio(std::size_t robot_count, const RadioModel& model, std::mt19937_64 generator)
    : model_(model),
      generator_(std::move(generator)),
      received_(robot_count, std::vector<std::optional<formation::RobotState>>(robot_count)),
      silent_(robot_count, false) {}

void Radio::set_silent(formation::RobotIndex robot, bool silent) { silent_[robot] = silent; }

void Radio::broadcast(formation::RobotIndex from, const formation::RobotState& state, double now_s) {
  for (formation::RobotIndex to = 0; to < received_.size(); ++to) {
    if (to == from) continue;
    ++sent_;
    // One draw per message, lost or not, so the sequence does not depend on the outcome.
    if (uniform_(generator_) < model_.loss_probability || silent_[from]) {
      ++lost_;
      continue;
    }
    in_flight_.push_back({now_s + model_.latency_s, from, to, state});
  }
}

void Radio::deliver(double now_s) {
  // A small tolerance so a message sent exactly one latency ago counts as arrived.
  while (!in_flight_.empty() && in_flight_.front().arrival_s <= now_s + 1e-9) {
    const Message& m = in_flight_.front();
    std::optional<formation::RobotState>& slot = received_[m.to][m.from];
    if (!silent_[m.to] && (!slot || m.state.stamp_s >= slot->stamp_s)) slot = m.state;
    in_flight_.pop_front();
  }
}

}  // namespace harness
