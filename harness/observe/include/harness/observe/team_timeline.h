#pragma once

#include <cstddef>
#include <vector>

#include "formation/common/robot_state.h"
#include "harness/run/run_result.h"
#include "harness/scenario/observation_spec.h"

namespace harness {

/// A run's recording by control cycle: for every recorded time, each robot's sample.
/// RunResult::trajectory holds one row per robot per record, in robot order; this indexes
/// it without copying. The result must outlive the timeline.
class TeamTimeline {
 public:
  TeamTimeline(const RunResult& result, std::size_t robot_count);

  std::size_t records() const { return records_; }
  std::size_t robots() const { return robots_; }
  double time_s(std::size_t record) const { return at(record, 0).time_s; }
  const TrajectorySample& at(std::size_t record, formation::RobotIndex robot) const {
    return (*trajectory_)[record * robots_ + robot];
  }

  /// True when the robot's centre lies in the zone at the record.
  bool centre_in(const Zone& zone, std::size_t record, formation::RobotIndex robot) const;
  /// True when all four corners of the robot's footprint (`length_m` x `width_m` [m])
  /// lie in the zone at the record: the robot is wholly inside it.
  bool wholly_in(const Zone& zone, std::size_t record, formation::RobotIndex robot, double length_m,
                 double width_m) const;

 private:
  const std::vector<TrajectorySample>* trajectory_;
  std::size_t robots_;
  std::size_t records_;
};

}  // namespace harness
