#pragma once

#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "formation/common/robot_state.h"

namespace harness {

/// The radio between the robots: every broadcast reaches each other robot after a fixed
/// latency, unless lost; each link loses messages independently.
struct RadioModel {
  double latency_s = 0.02;        ///< >= 0
  double loss_probability = 0.0;  ///< in [0, 1]
};

class Radio {
 public:
  Radio(std::size_t robot_count, const RadioModel& model, std::mt19937_64 generator);

  /// Robot `from` sends its state at time `now_s`.
  void broadcast(formation::RobotIndex from, const formation::RobotState& state, double now_s);
  /// Hands over every message that has arrived by `now_s`.
  void deliver(double now_s);
  /// What robot `to` has received from each robot so far: the newest state by stamp, or
  /// nullopt when nothing arrived (its own slot stays empty).
  const std::vector<std::optional<formation::RobotState>>& received_by(formation::RobotIndex to) const {
    return received_[to];
  }

  /// A silent robot's radio neither sends nor receives (a blackout, a lost robot): its
  /// broadcasts count as lost and messages to it are dropped on arrival.
  void set_silent(formation::RobotIndex robot, bool silent);

  std::size_t sent() const { return sent_; }
  std::size_t lost() const { return lost_; }

 private:
  struct Message {
    double arrival_s;
    formation::RobotIndex from;
    formation::RobotIndex to;
    formation::RobotState state;
  };

  RadioModel model_;
  std::mt19937_64 generator_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::deque<Message> in_flight_;  // in arrival order: the latency is the same for all
  std::vector<std::vector<std::optional<formation::RobotState>>> received_;
  std::vector<bool> silent_;
  std::size_t sent_ = 0;
  std::size_t lost_ = 0;
};

}  // namespace harness
