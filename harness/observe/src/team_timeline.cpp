#include "harness/observe/team_timeline.h"

namespace harness {

TeamTimeline::TeamTimeline(const RunResult& result, std::size_t robot_count)
    : trajectory_(&result.trajectory), robots_(robot_count), records_(result.trajectory.size() / robot_count) {}

bool TeamTimeline::centre_in(const Zone& zone, std::size_t record, formation::RobotIndex robot) const {
  return zone.contains(at(record, robot).pose.translation_m);
}

bool TeamTimeline::wholly_in(const Zone& zone, std::size_t record, formation::RobotIndex robot, double length_m,
                             double width_m) const {
  const formation::Pose2& T_world_robot = at(record, robot).pose;
  for (const double u : {-0.5 * length_m, 0.5 * length_m}) {
    for (const double v : {-0.5 * width_m, 0.5 * width_m}) {
      if (!zone.contains(T_world_robot.transform_point({u, v}))) return false;
    }
  }
  return true;
}

}  // namespace harness
