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
  /// The box beside a follower, along the leader's heading, in which an earlier-listed
  /// follower makes it give way [m]: ahead_m > 0 ahead of its centre, behind_m >= 0 behind
  /// it, side_m > 0 to either side at most. For each pair the side is also below the
  /// pair's rest distance by half the footprint's width: only followers squeezed together
  /// give way, or a compact shape would give way at rest and never move.
  double ahead_m = 0.8;
  double behind_m = 0.6;
  double side_m = 1.5;
  /// The forward speed a follower giving way is held to [m/s], >= 0.
  double speed_mps = 0.05;
};

/// Giving way, a rule of the safety governor beyond the paper: of two followers entering a
/// narrowing side by side, pulled together by their links to the leader and neither seeing
/// the other with a forward laser, the one listed later falls in behind the other.
class GiveWay {
 public:
  /// `shape_offsets_leader_m`: the rest shape (empty when the config gave none: then a
  /// linked pair's rest distance sizes its box, and side_m an unlinked pair's).
  GiveWay(const GiveWayOptions& options, const FormationSpec& spec,
          const std::vector<Eigen::Vector2d>& shape_offsets_leader_m, RobotIndex self, const Footprint& footprint);

  /// Whether a fresh follower listed before this one is beside it this cycle, by the
  /// radio's states: ahead and side taken along the leader's heading when the leader is
  /// fresh (a follower turned towards its neighbour would otherwise see it "ahead"), else
  /// along its own. Always false for the leader, or when giving way is off.
  /// side_of(k): the box's half width towards earlier follower k [m] (<= 0: never).
  bool beside_earlier_follower(const ControlInput& input, const InputCheck& inputs) const;

  const GiveWayOptions& options() const { return options_; }
  double side_of(RobotIndex k) const { return side_m_[k]; }

 private:
  GiveWayOptions options_;
  std::vector<double> side_m_;  // by earlier follower
  RobotIndex leader_;
  RobotIndex self_;
};

}  // namespace formation
