#pragma once

#include <optional>

#include <Eigen/Core>

namespace formation {

/// Options of TurnRound (YAML `controller.turn_round`).
struct TurnRoundOptions {
  bool enabled = true;
  /// A force is behind the robot when its bearing from the heading is above this
  /// [deg], in (90, 180).
  double behind_deg = 135.0;
  /// How long the force must stay behind before the robot turns round [s], > 0.
  double after_s = 3.0;
  /// A force below this fraction of controller.max_total_force_N never starts a turn
  /// round, in [0, 1].
  double min_force_fraction = 0.1;
};

/// A follower whose force stays behind it turns round towards the force. Eq. 10-11 turn a
/// robot by the force's lateral part, which fades to nothing straight behind, and a robot
/// that does not drive backwards (controller.drive_backward) does not follow the
/// backward part: a follower facing away from its place dithers about the half turn.
/// Once the force has stayed behind for after_s, the whole force turns the robot, the way
/// the force was to the side then, until the force is ahead of its side; a force that
/// swings behind now and then, as a waiting follower's does, turns nothing.
class TurnRound {
 public:
  /// `max_total_force_N` > 0: the bound on the total force.
  TurnRound(const TurnRoundOptions& options, double max_total_force_N);

  /// The force to drive by [N, robot frame] at `now_s` [s] for the total force
  /// `force_robot_N` [N, robot frame]: the same, or while turning round, the whole of it
  /// sideways. `may_turn` false (the follower gives way) ends a turn round and its clock.
  Eigen::Vector2d apply(const Eigen::Vector2d& force_robot_N, double now_s, bool may_turn);
  bool turning() const { return direction_ != 0; }

 private:
  void stop();

  TurnRoundOptions options_;
  double behind_rad_;
  double min_force_N_;
  std::optional<double> behind_since_s_;
  int direction_ = 0;  // +1 to the left, -1 to the right, 0 not turning round
};

}  // namespace formation
