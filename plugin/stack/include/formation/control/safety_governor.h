#pragma once

#include <optional>

#include "formation/control/braking_limit.h"
#include "formation/control/give_way.h"
#include "formation/control/own_track.h"
#include "formation/control/stall_relief.h"

namespace formation {

/// Options of the safety governor (YAML `controller.governor`), one block per constraint.
struct SafetyGovernorOptions {
  BrakingLimitOptions braking_limit;
  GiveWayOptions give_way;
  StallReliefOptions stall_relief;
};

/// The cycle's fourth stage, beyond the paper: the constraints between the forces and the
/// motion generator that keep the robot from touching what it knows of.
///
/// - BrakingLimit: speed and turn caps that let the footprint stop short of every return,
///   remembered return and teammate's zone.
/// - GiveWay: a follower beside one with the right of way holds back.
/// - StallRelief: a follower held in place is relieved (walls it is past push it only
///   across), or, stalled while giving way, backs off over its own track (OwnTrack), along
///   the arc back to where it was or straight, as far as the braking limit's points behind
///   it allow.
class SafetyGovernor {
 public:
  SafetyGovernor(const SafetyGovernorOptions& options, const FormationSpec& spec,
                 const std::vector<Eigen::Vector2d>& shape_offsets_leader_m, RobotIndex self, const RobotModel& robot);

  /// Followers, before the environment force: records the own track, decides giving way
  /// and stall relief for this cycle (diag->giving_way, diag->stall_relief).
  void assess(const ControlInput& input, const InputCheck& inputs, const MemoryFrame::Update& frame,
              ControlDiagnostics* diag);

  /// The caps on this cycle's command: the braking limit's when it is on and there is a
  /// scan (`placed_scan`, as EnvironmentStage placed it), then giving way's. The command
  /// may stay on for `hold_s` [s] (CommandHold).
  SpeedCaps limit(const ControlInput& input, const InputCheck& inputs, const LaserScan* placed_scan,
                  const MemoryFrame::Update& frame, const MotionGenerator& motion, double dt_s, double hold_s,
                  ControlDiagnostics* diag);

  /// A back-off's command this cycle: reverse at `speed_mps` [m/s] (> 0) along the arc of
  /// `curvature_per_m` [1/m] (robot frame, as OwnTrack's; 0: straight back).
  struct BackOff {
    double speed_mps;
    double curvature_per_m;
  };
  /// This cycle's back-off, or nullopt when the follower is not backing off, or has no
  /// room it can move in (which ends the back-off). Call after limit().
  std::optional<BackOff> back_off(const ControlInput& input, const MemoryFrame::Update& frame, bool has_scan,
                                  double hold_s, ControlDiagnostics* diag);

  /// Appends the braking limit's remembered returns that `placed_scan` does not cover
  /// (robot frame at frame.T_memory_robot, m), as of its last cycle; none when it is off.
  void append_remembered_unseen(const LaserScan& placed_scan, const MemoryFrame::Update& frame,
                                std::vector<Eigen::Vector2d>* points_robot_m) const {
    if (braking_limit_on()) braking_limit_.append_remembered_unseen(placed_scan, frame, points_robot_m);
  }

  /// The memory's frame changed or jumped: forget remembered returns and the own track.
  void forget();
  bool braking_limit_on() const { return braking_limit_.options().enabled; }
  std::size_t remembered_returns() const { return braking_limit_.remembered_returns(); }

 private:
  // The curvature [1/m] of the arc back to where the own track was `reach_m` [m] from
  // here; 0 when that lies beside or ahead of the rear, or the track is shorter.
  double way_back_curvature_per_m(const MemoryFrame::Update& frame, double reach_m) const;

  SafetyGovernorOptions options_;
  RobotModel robot_;
  BrakingLimit braking_limit_;
  GiveWay give_way_;
  StallRelief stall_relief_;
  OwnTrack own_track_;  // in the memory's frame
  StallResponse stall_ = StallResponse::kNone;
  bool giving_way_ = false;
};

}  // namespace formation
