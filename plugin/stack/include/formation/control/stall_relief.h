#pragma once

#include <optional>

#include <Eigen/Core>

namespace formation {

/// When a follower counts as stalled, and when it is going again (YAML
/// `controller.governor.stall_relief`). Distances in metres, speeds in metres per second,
/// times in seconds, positions in any fixed frame (the controller gives the localisation's
/// world frame).
struct StallReliefOptions {
  /// Whether stall relief is on (both its parts; off, a held follower waits).
  bool enabled = true;
  /// A follower that has not moved stall_distance_m within this long is stalled [s], > 0.
  double stall_time_s = 12.0;
  /// ... this far [m], > 0.
  double stall_distance_m = 0.25;
  /// Relief lasts until the follower is this far from where it stalled [m], > 0.
  double release_distance_m = 1.0;
  /// Whether a follower that stalls while giving way backs off (StallResponse::kBackOff);
  /// when false, waiting its turn never counts as a stall, however long it lasts.
  bool back_off = true;
  /// A back-off ends once the follower is this far from where it began [m], > 0 ...
  double back_off_distance_m = 0.5;
  /// ... and goes no faster than this [m/s], > 0.
  double back_off_speed_mps = 0.1;
};

/// What a stalled follower does (StallRelief::update).
enum class StallResponse {
  kNone,     ///< not stalled: the structure's forces alone
  kRelief,   ///< stalled, not giving way: walls it is past push it only across
  kBackOff,  ///< stalled while giving way: it backs off over its own track
};

/// Tells a follower that is held in place from one that is moving or waiting its turn,
/// and says how it is to get going again.
///
/// Progress is measured by two clocks, each from an anchor, a position and a time: one
/// runs while the follower does not give way, the other while it does (and back_off is
/// on). A clock's anchor moves to the follower's position and time on every cycle in which
/// the follower is stall_distance_m or more from it, or its clock does not run. Once an
/// anchor is older than stall_time_s, the follower is stalled, at its position then:
/// - not giving way, it is relieved until it is release_distance_m from there (at the
///   narrow passage's mouth: the funnel's walls, whose ends it is past, held it back
///   against its links' pull into the zone); relieved, its giving-way clock still runs, and
///   held while it gives way it backs off as below (a relieved follower that gives way to
///   another at the mouth stood in that one's way);
/// - giving way, it backs off until it is back_off_distance_m from there, it gives way no
///   more, or its way back is blocked (stop_back_off): two followers wedged side by side at
///   the mouth, each nosed in towards the other, and neither can go on or turn.
/// After either, both clocks start again from that cycle. Deterministic: a function of
/// the positions, times and flags given.
class StallRelief {
 public:
  explicit StallRelief(const StallReliefOptions& options) : options_(options) {}

  /// Updates with this cycle's position `p_m` at `now_s` and whether the follower gives way
  /// this cycle; returns what it is to do this cycle. A time before a clock's anchor's (a
  /// clock set back) moves that anchor there.
  StallResponse update(double now_s, const Eigen::Vector2d& p_m, bool giving_way);

  /// Ends a back-off whose way back is blocked, at `now_s` and `p_m`: both clocks start
  /// again from there. Does nothing when no back-off is on.
  void stop_back_off(double now_s, const Eigen::Vector2d& p_m);

  bool relieved() const { return relief_from_m_.has_value(); }
  bool backing_off() const { return back_off_from_m_.has_value(); }

 private:
  struct Anchor {
    std::optional<double> s;
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
  };
  // Moves `anchor` to this cycle unless its clock runs and the follower has not gone
  // stall_distance_m from it; returns whether it is older than stall_time_s.
  bool stalled(Anchor* anchor, double now_s, const Eigen::Vector2d& p_m, bool runs) const;
  void restart_clocks();

  StallReliefOptions options_;
  Anchor relief_anchor_;    // runs while not giving way
  Anchor back_off_anchor_;  // runs while giving way
  std::optional<Eigen::Vector2d> relief_from_m_;
  std::optional<Eigen::Vector2d> back_off_from_m_;
};

}  // namespace formation
