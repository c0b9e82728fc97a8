#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/control/control_input.h"
#include "formation/control/input_check.h"
#include "formation/robot/footprint.h"
#include "formation/structure/formation_spec.h"

namespace formation {

/// Options of giving way (YAML `controller.governor.give_way`).
struct GiveWayOptions {
  /// Whether followers give way at all.
  bool enabled = true;
  /// The box beside a follower, along the leader's heading, in which another follower
  /// with the right of way makes it give way [m]: along_m > 0 ahead of or behind its
  /// centre, side_m > 0 to either side at most. For each pair the side is also below
  /// the pair's rest distance by half the footprint's width: only followers squeezed
  /// together give way, or a compact shape would give way at rest and never move.
  double along_m = 0.8;
  double side_m = 1.5;
  /// The forward speed a follower giving way is held to [m/s], >= 0.
  double speed_mps = 0.05;
};

/// Giving way, a rule of the safety governor beyond the paper: of two followers entering a
/// narrowing side by side, pulled together by their links to the leader and neither seeing
/// the other with a forward laser, the one behind falls in behind the other. The right of
/// way goes to the one nearer the leader by more than half the footprint's length (its body
/// is then past the other's centre; a leader turning on the spot changes no distance);
/// nearer level than that, to the one listed first. A pair always agrees on who yields, and
/// each choice widens its own lead. A pair drawing apart sideways is taking its shape back:
/// no yield starts then, and one ends when they draw apart faster than `speed_mps`.
class GiveWay {
 public:
  /// `shape_offsets_leader_m`: the rest shape (empty when the config gave none: then a
  /// linked pair's rest distance sizes its box, and side_m an unlinked pair's).
  GiveWay(const GiveWayOptions& options, const FormationSpec& spec,
          const std::vector<Eigen::Vector2d>& shape_offsets_leader_m, RobotIndex self, const Footprint& footprint);

  /// Whether this follower gives way this cycle, to a fresh follower with the right of way
  /// beside it, by the radio's states (positions [m] and velocities [m/s] in the world
  /// frame): along and side taken along the leader's heading when the leader is fresh (a
  /// follower turned towards its neighbour would otherwise see it "ahead"), else along its
  /// own. Call once a cycle: whether it gave way last cycle counts. Always false for the
  /// leader, or when giving way is off.
  /// side_of(k): the box's half width towards follower k [m] (<= 0: never).
  bool yields_to_teammate(const ControlInput& input, const InputCheck& inputs);

  const GiveWayOptions& options() const { return options_; }
  double side_of(RobotIndex k) const { return side_m_[k]; }

 private:
  GiveWayOptions options_;
  std::vector<double> side_m_;  // by follower
  double level_m_;              // nearer level than this along the way, listing decides
  std::vector<bool> yielding_to_;  // by follower, as of the last cycle
  RobotIndex leader_;
  RobotIndex self_;
};

}  // namespace formation
