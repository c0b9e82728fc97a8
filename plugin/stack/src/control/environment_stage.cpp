#include "formation/control/environment_stage.h"

namespace formation {

EnvironmentStage::EnvironmentStage(const ScanPipelineOptions& scan, const EnvironmentForceOptions& environment)
    : pipeline_(scan), options_(environment) {}

const LaserScan& EnvironmentStage::perceive(const LaserScan& scan, const MemoryFrame::Update& frame,
                                            const VelocityCommand& velocity, ProcessedScan* out) {
  const LaserScan& placed = held_scan_.place(scan, frame.T_memory_robot, frame.stamp_s, velocity);
  pipeline_.process(placed, out);
  return placed;
}

void EnvironmentStage::compute(const ProcessedScan& scan, const std::optional<LeaderView>& leader, bool relieved,
                               EnvironmentForce* out) {
  options_.past_walls_push_only_across = relieved;
  compute_environment_force(scan.segments_robot, leader, options_, out);
}

}  // namespace formation
