#pragma once

#include <optional>

#include <Eigen/Core>

namespace formation {

/// When a follower counts as stalled, and when it is going again (ControllerOptions'
/// stall relief). Distances in metres, times in seconds, positions in any fixed frame
/// (the controller gives the localisation's world frame).
struct StallReliefOptions {
  /// A follower that has not moved stall_distance_m within this long, while not giving
  /// way, is stalled [s], > 0.
  double stall_time_s = 20.0;
  /// ... this far [m], > 0.
  double stall_distance_m = 0.25;
  /// Relief lasts until the follower is this far from where it stalled [m], > 0.
  double release_distance_m = 1.0;
};

/// Tells a follower that is held in place (a narrow passage's mouth: the funnel's walls
/// pushing it back against its links) from one that is moving or waiting its turn.
///
/// Progress is measured from an anchor, a position and a time. The anchor moves to the
/// follower's position and time on every cycle in which the follower is stall_distance_m
/// or more from it, or gives way (a follower waiting for the one before it is not
/// stalled, however long it waits). Once the anchor is older than stall_time_s, relief
/// starts, at the follower's position then; it ends once the follower is
/// release_distance_m from there, and the anchor starts again from that cycle.
/// Deterministic: a function of the positions and times given.
class StallRelief {
 public:
  explicit StallRelief(const StallReliefOptions& options) : options_(options) {}

  /// Updates with this cycle's position `p_m` at `now_s` and whether the follower gives way
  /// this cycle; returns whether relief holds this cycle. A time before the anchor's (a
  /// clock set back) moves the anchor there.
  bool update(double now_s, const Eigen::Vector2d& p_m, bool giving_way);

  bool active() const { return relief_from_m_.has_value(); }

 private:
  StallReliefOptions options_;
  std::optional<double> anchor_s_;
  Eigen::Vector2d anchor_m_ = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> relief_from_m_;
};

}  // namespace formation
