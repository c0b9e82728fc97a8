#pragma once

#include "formation/control/control_input.h"
#include "formation/control/input_check.h"
#include "formation/structure/formation_spec.h"

namespace formation {

/// Options of giving way (YAML `controller.governor.give_way`).
struct GiveWayOptions {
  /// Whether followers give way at all.
  bool enabled = true;
  /// The box beside a follower, along the leader's heading, in which an earlier-listed
  /// follower makes it give way [m]: ahead_m > 0 ahead of its centre, behind_m >= 0 behind
  /// it, side_m > 0 to either side. side_m stays below the rest shape's spacing of
  /// followers side by side, or the shape would never recover.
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
  GiveWay(const GiveWayOptions& options, const FormationSpec& spec, RobotIndex self);

  /// Whether a fresh follower listed before this one is beside it this cycle, by the
  /// radio's states: ahead and side taken along the leader's heading when the leader is
  /// fresh (a follower turned towards its neighbour would otherwise see it "ahead"), else
  /// along its own. Always false for the leader, or when giving way is off.
  bool beside_earlier_follower(const ControlInput& input, const InputCheck& inputs) const;

  const GiveWayOptions& options() const { return options_; }

 private:
  GiveWayOptions options_;
  RobotIndex leader_;
  RobotIndex self_;
};

}  // namespace formation
