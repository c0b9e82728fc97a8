#pragma once

#include <optional>

#include "formation/common/laser_scan.h"
#include "formation/common/pose2.h"
#include "formation/control/held_scan.h"
#include "formation/control/memory_frame.h"
#include "formation/environment/environment_force.h"
#include "formation/environment/scan_pipeline.h"

namespace formation {

/// The cycle's third stage: the laser scan through the scan pipeline (security distance,
/// outlier filter, split-and-merge) and, for a follower, the environment force E_i of the
/// segments whose influence zone holds the robot (eq. 7-9). Options: ScanPipelineOptions
/// (YAML `scan`) and EnvironmentForceOptions (`environment`).
///
/// A scan given again (one lost in between) or late is placed where its returns are now
/// (HeldScan), from the robot's stamped pose in the memory's frame (MemoryFrame).
class EnvironmentStage {
 public:
  EnvironmentStage(const ScanPipelineOptions& scan, const EnvironmentForceOptions& environment);

  /// Processes `scan`, the robot at frame.T_memory_robot (m, rad) in the memory's frame
  /// at frame.stamp_s with `velocity` (forward m/s, yaw rad/s), into `out`; returns the scan
  /// as placed, valid until the next call.
  const LaserScan& perceive(const LaserScan& scan, const MemoryFrame::Update& frame, const VelocityCommand& velocity,
                            ProcessedScan* out);
  /// The memory's frame changed or jumped: a held scan is placed afresh.
  void forget() { held_scan_.forget(); }

  /// E_i in the robot frame [N] from `scan`'s segments, with the leader as this robot sees
  /// it when fresh. `relieved`: the follower is stalled and relieved (StallRelief), so walls
  /// it is past in the leader's direction push it only across the leader's heading.
  void compute(const ProcessedScan& scan, const std::optional<LeaderView>& leader, bool relieved,
               EnvironmentForce* out);

 private:
  ScanPipeline pipeline_;
  HeldScan held_scan_;
  EnvironmentForceOptions options_;
};

}  // namespace formation
