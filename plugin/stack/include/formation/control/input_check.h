#pragma once

#include <optional>
#include <vector>

#include "formation/control/control_input.h"
#include "formation/structure/formation_spec.h"
#include "formation/structure/spring_damper.h"

namespace formation {

/// What a robot does when a teammate it is linked to goes stale.
enum class StaleTeammatePolicy {
  /// Brake to a stop at the acceleration limits until every linked teammate is fresh
  /// again (the default: a spring force from a position seen long ago is never applied).
  kBrake,
  /// Drop the links to stale teammates and go on with the fresh ones; brake when no
  /// fresh link is left. For teams that must keep moving when one robot is lost.
  kDropLinks,
};

/// Options of the cycle's first stage: how old its inputs may be (YAML `controller.inputs`).
struct InputCheckOptions {
  /// A teammate state older than this is stale [s], > 0.
  double teammate_timeout_s = 1.0;
  /// A follower whose newest scan is older than this brakes (no obstacle data); a leader's
  /// planner is given no scan, and asks to stop (scan_is_fresh) [s], > 0.
  double scan_timeout_s = 0.5;
  StaleTeammatePolicy stale_teammate_policy = StaleTeammatePolicy::kBrake;
};

/// Whether `state` is usable at `now_s` [s, the formation's common clock]: finite, and its
/// stamp within options.teammate_timeout_s of now either way (a stamp from the future
/// beyond the timeout means the clocks disagree: as unusable as an old one).
bool state_is_fresh(const std::optional<RobotState>& state, double now_s, const InputCheckOptions& options);

/// Whether `scan` is recent enough to act on at `now_s` [s]: its stamp is finite and within
/// options.scan_timeout_s of now, either way. A follower brakes on a scan that is not
/// (SafeStopReason::kScanStale); a leader is given none instead (leader_scan_if_fresh).
bool scan_is_fresh(const LaserScan& scan, double now_s, const InputCheckOptions& options);

/// The scan a leader's caller hands the leader's attraction source and controller at
/// `now_s` [s]: `scan` while it is fresh (scan_is_fresh), else null, so that the planner
/// asks to stop (AttractionStatus::kNoScan). RobotCycle goes by it, in the Player driver
/// and the harness alike.
const LaserScan* leader_scan_if_fresh(const LaserScan* scan, double now_s, const InputCheckOptions& options);

/// The cycle's first stage: decides whether the inputs allow the robot to move, and which
/// teammates' states the structure may use.
///
/// Safe behaviour (documented choice): the robot brakes when its own state or the clock is
/// not finite; when a linked teammate is stale (policy kBrake) or no linked teammate is
/// fresh (kDropLinks; a robot with no links at all, a formation of one, waits for none);
/// as leader, when its attraction source reports a status that requires_stop(); as
/// follower, without a scan younger than scan_timeout_s. With AngleReference::kLeaderHeading a follower's torsional links also need the leader's
/// heading, so for such a follower a stale leader counts as a stale teammate even when the
/// two are not linked. It resumes by itself once the data are fresh again.
class InputCheck {
 public:
  InputCheck(const FormationSpec& spec, RobotIndex self, const InputCheckOptions& options);

  /// Checks `input`; returns why the robot must brake, or nullopt. Fills
  /// diag->stale_teammates, and the endpoints and freshness read below.
  std::optional<SafeStopReason> check(const ControlInput& input, ControlDiagnostics* diag);

  /// This cycle's link endpoints: endpoints()[k] is robot k's position and velocity when
  /// k is this robot or a fresh linked teammate, nullopt otherwise (world, m and m/s).
  const std::vector<std::optional<LinkEndpoint>>& endpoints() const { return endpoints_; }
  /// Whether robot k's state was fresh this cycle (this robot's own slot: false).
  bool fresh(RobotIndex k) const { return fresh_[k]; }
  /// Whether the leader's state is usable this cycle (always, for the leader itself).
  bool leader_fresh() const { return leader_fresh_; }
  const InputCheckOptions& options() const { return options_; }

 private:
  FormationSpec spec_;
  RobotIndex self_;
  InputCheckOptions options_;
  bool torsion_needs_leader_ = false;
  std::vector<bool> linked_;  // linked_[k]: a link joins this robot and robot k
  bool has_links_ = false;
  std::vector<bool> fresh_;
  bool leader_fresh_ = false;
  std::vector<std::optional<LinkEndpoint>> endpoints_;
};

}  // namespace formation
