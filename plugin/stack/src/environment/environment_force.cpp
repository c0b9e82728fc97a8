#include "formation/environment/environment_force.h"

#include <algorithm>
#include <cmath>

#include "formation/common/saturation.h"

namespace formation {
namespace {

// Below this distance the robot centre is taken to be on the segment's line [m].
constexpr double kOnLine_m = 1e-6;

// Ft of eq. 8 for a segment whose line runs along `ut_line` (robot frame): `magnitude_N`
// along the line towards the projection of the robot-to-leader vector, unless the line lies
// within the corridor threshold of the leader's heading (recorded in `force`).
void add_tangential(const Eigen::Vector2d& ut_line, double magnitude_N, const LeaderView& leader,
                    const EnvironmentForceOptions& options, SegmentForce* force) {
  const Eigen::Vector2d leader_heading(std::cos(leader.heading_robot_rad), std::sin(leader.heading_robot_rad));
  const double line_angle_rad = std::acos(std::min(1.0, std::abs(ut_line.dot(leader_heading))));
  force->corridor_exception = line_angle_rad < options.corridor_angle_threshold_rad;
  const double projection = leader.p_robot_m.dot(ut_line);
  if (!force->corridor_exception && projection != 0.0) {
    force->tangential_robot_N = magnitude_N * (projection > 0.0 ? ut_line : Eigen::Vector2d(-ut_line));
  }
}

// Saturates a segment's force at max_segment_force_N, scaling both components alike so the
// reported parts still add up to the applied force; returns the applied force.
Eigen::Vector2d bounded_segment_force(const EnvironmentForceOptions& options, SegmentForce* force) {
  const Eigen::Vector2d sum = force->repulsive_robot_N + force->tangential_robot_N;
  const SaturatedVector bounded = saturate_norm(sum, options.max_segment_force_N);
  if (bounded.saturated) {
    const double scale = bounded.value.norm() / sum.norm();
    force->repulsive_robot_N *= scale;
    force->tangential_robot_N *= scale;
    force->saturated = true;
  }
  return bounded.value;
}

}  // namespace

bool in_influence_zone(const LineSegment& segment_robot, double margin_m) {
  const Eigen::Vector2d along = segment_robot.end_m - segment_robot.start_m;
  const double length_m = along.norm();
  if (length_m < 1e-12) return false;
  // Position of the robot centre's projection along the segment, from start [m].
  const double t_m = (Eigen::Vector2d::Zero() - segment_robot.start_m).dot(along) / length_m;
  return t_m >= -margin_m && t_m <= length_m + margin_m;
}

void compute_environment_force(const std::vector<LineSegment>& segments_robot,
                               const std::optional<LeaderView>& leader,
                               const EnvironmentForceOptions& options, EnvironmentForce* out) {
  out->clear();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const LineSegment& segment : segments_robot) {
    if (segment.length_m() < 1e-12) {
      ++out->outside_influence_zone;
      continue;
    }
    const Eigen::Vector2d ut_line = segment.direction();
    // Foot of the perpendicular from the robot centre (the origin) to the line.
    const Eigen::Vector2d foot = segment.start_m - segment.start_m.dot(ut_line) * ut_line;
    if (!in_influence_zone(segment, options.influence_zone_margin_m)) {
      ++out->outside_influence_zone;
      // Beyond the zone: pushed off the line, k / d^2 with d to the nearer end, only for
      // lines along the robot's heading (endpoint_max_angle_rad, robot frame x).
      if (!options.endpoint_repulsion || foot.norm() <= kOnLine_m ||
          std::abs(ut_line.x()) < std::cos(options.endpoint_max_angle_rad)) {
        continue;
      }
      SegmentForce force;
      force.segment_robot = segment;
      force.from_endpoint = true;
      force.distance_m = std::sqrt(std::min(segment.start_m.squaredNorm(), segment.end_m.squaredNorm()));
      const double magnitude_N = options.repulsion_gain_Nm2 / (force.distance_m * force.distance_m);
      force.repulsive_robot_N = -foot / foot.norm() * magnitude_N;
      // Ft only when the segment's near end lies between the robot and the leader along
      // the line: a funnel's wall leading on towards the leader, not one the robot is past
      // in the leader's direction, which would guide it away past the end of the wall.
      if (leader) {
        const double t_robot_m = -segment.start_m.dot(ut_line);  // the robot's projection, from start
        const double t_leader_m = (leader->p_robot_m - segment.start_m).dot(ut_line);
        const double length_m = segment.length_m();
        if ((t_robot_m < 0.0 && t_leader_m > 0.0) || (t_robot_m > length_m && t_leader_m < length_m)) {
          add_tangential(ut_line, magnitude_N, *leader, options, &force);
        } else if (options.past_walls_push_only_across) {
          const Eigen::Vector2d leader_heading(std::cos(leader->heading_robot_rad), std::sin(leader->heading_robot_rad));
          force.repulsive_robot_N -= force.repulsive_robot_N.dot(leader_heading) * leader_heading;
        }
      }
      sum += bounded_segment_force(options, &force);
      out->influential.push_back(force);
      continue;
    }
    SegmentForce force;
    force.segment_robot = segment;
    force.distance_m = foot.norm();

    Eigen::Vector2d un;
    double magnitude_N;
    if (force.distance_m > kOnLine_m) {
      un = -foot / force.distance_m;
      magnitude_N = options.repulsion_gain_Nm2 / (force.distance_m * force.distance_m);
    } else {
      // The robot centre is on the line (a collision): un is undefined. The free side is
      // the one the laser looked from. Segments run in beam order, and beams sweep
      // counter-clockwise (increasing angle), so the sensor lies to the left of start->end:
      // un = rot90(ut). The push is the bounded maximum.
      un = Eigen::Vector2d(-ut_line.y(), ut_line.x());
      magnitude_N = options.max_segment_force_N;
    }
    force.repulsive_robot_N = magnitude_N * un;

    if (leader) add_tangential(ut_line, magnitude_N, *leader, options, &force);
    sum += bounded_segment_force(options, &force);
    out->influential.push_back(force);
  }
  const SaturatedVector total = saturate_norm(sum, options.max_environment_force_N);
  out->total_robot_N = total.value;
  out->saturated = total.saturated;
}

}  // namespace formation
