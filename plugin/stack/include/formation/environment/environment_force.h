#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formation/environment/line_segment.h"

namespace formation {

/// Parameters of the environment forces (paper, IV-B, eq. 7-9).
struct EnvironmentForceOptions {
  /// k of eq. 7-8: each influential segment pushes with k / d^2 [N m^2], >= 0. With the
  /// default, a wall 0.4 m from the robot centre (0.15 m from a Pioneer's side) pushes
  /// with 25 N, more than two saturated links (StructureGains::max_link_force_N) pull.
  double repulsion_gain_Nm2 = 4.0;
  /// Corridor exception: a segment whose line makes an angle below this with the leader's
  /// heading gives no tangential force [rad], in [0, pi/2].
  double corridor_angle_threshold_rad = 0.26;  // 15 degrees
  /// Widens each influence zone by this much beyond both segment ends [m], >= 0 (0: the
  /// paper's strip, swept orthogonally to the segment).
  double influence_zone_margin_m = 0.0;
  /// Open point decided here: the paper's zone leaves blind spots at convex corners and door
  /// jambs, where the robot lies in no segment's zone and nothing holds it off the corner.
  /// With this on, a robot beyond a segment's zone is still pushed off the segment's line
  /// (the paper's normal un, so two jambs of a door push sideways, never back), with
  /// k / d^2, d its distance to the segment's nearer end, and, when that end lies between
  /// the robot and the leader's projection on the line, guided along it towards the leader
  /// with the same magnitude (the paper's Ft). The force is
  /// continuous at the zone's edge, where that distance is the orthogonal one. (Before: a
  /// 0.3 m margin with the orthogonal distance, whose force jumps on at the margin; the
  /// follower on the inside of a right-angle turn touched the corner in 67 of 100 seeds of
  /// the three corridors; with this, none in 30. Without the tangential part, a funnel's
  /// wall, seen from beyond its end, pushed the followers back from the narrow passage, and
  /// the formation stopped in front of it in 1000 seeds of 1000; with it, 670 passed and 4
  /// collided. With it also for a wall the robot is past, 908 passed and 10 collided, and a
  /// follower that had turned away from a door in a cross wall was held against the wall.)
  bool endpoint_repulsion = true;
  /// ... for segments whose line lies within this angle of the robot's heading [rad], in
  /// [0, pi/2]: a wall beside the robot whose seen part begins ahead of its centre (the
  /// laser looks forward), or the corner it turns round. A line across its way, a wall
  /// with a door in it, would push it back from the door. (45 degrees: 6 collisions in
  /// 30 seeds of the three corridors; 70: none, and a column passes a door.)
  double endpoint_max_angle_rad = 1.22173;  // 70 degrees
  /// A wall beyond whose zone the robot lies, with its near end not between the robot and
  /// the leader (the robot is past it in the leader's direction), pushes it only across
  /// the leader's heading: the part of Fr along the heading is dropped. Not a config key:
  /// EnvironmentStage sets it while a follower is relieved from a stall (StallRelief).
  bool past_walls_push_only_across = false;
  /// Bound on the force of one segment, repulsive plus tangential [N], > 0.
  double max_segment_force_N = 40.0;
  /// Bound on E_i, the sum over segments [N], > 0.
  double max_environment_force_N = 40.0;
};

/// Where the leader is and where it heads, seen from the robot (robot frame).
struct LeaderView {
  Eigen::Vector2d p_robot_m = Eigen::Vector2d::Zero();
  double heading_robot_rad = 0.0;
};

/// The force of one segment whose influence zone contains the robot.
struct SegmentForce {
  LineSegment segment_robot;
  /// d of eq. 7: orthogonal distance from the robot centre to the segment's line [m] (to
  /// its nearer end when from_endpoint).
  double distance_m = 0.0;
  /// Fr of eq. 7 in the robot frame [N].
  Eigen::Vector2d repulsive_robot_N = Eigen::Vector2d::Zero();
  /// Ft of eq. 8 in the robot frame [N]; zero under the corridor exception.
  Eigen::Vector2d tangential_robot_N = Eigen::Vector2d::Zero();
  bool corridor_exception = false;
  bool saturated = false;
  /// The robot lay beyond the segment's zone and was pushed off its nearer end.
  bool from_endpoint = false;
};

/// E_i (eq. 9) and how it was made.
struct EnvironmentForce {
  Eigen::Vector2d total_robot_N = Eigen::Vector2d::Zero();
  bool saturated = false;
  /// The segments whose influence zone contains the robot, with their forces.
  std::vector<SegmentForce> influential;
  /// How many segments were discarded because the robot was outside their zone.
  std::size_t outside_influence_zone = 0;

  void clear() {
    total_robot_N.setZero();
    saturated = false;
    influential.clear();
    outside_influence_zone = 0;
  }
};

/// True when the robot centre (the origin of the segment's frame) lies in the segment's
/// influence zone: the infinite strip swept by moving the segment orthogonally to itself,
/// widened by `margin_m` beyond each end [m].
bool in_influence_zone(const LineSegment& segment_robot, double margin_m);

/// Computes E_i (eq. 7-9) from segments in the robot frame.
///
/// Fr = k/d^2 un, un the unit normal from the segment's line to the robot centre. Ft =
/// k/d^2 ut, ut along the segment towards the projection of the robot-to-leader vector;
/// it is zero when `leader` is nullopt (no fresh leader state: no direction to guide to),
/// when that projection is zero, or under the corridor exception. Each segment's force is
/// saturated at max_segment_force_N and the sum at max_environment_force_N. A robot centre
/// on a segment's line (d = 0, a collision) is pushed along the normal at the side of the
/// sensor, with the bounded maximum. With endpoint_repulsion, a segment whose zone does
/// not contain the robot still acts on it when the line lies within endpoint_max_angle_rad
/// of the robot's heading: Fr off its line, with d the distance to the segment's nearer
/// end, and Ft along it as above when that end lies between the robot and the leader's
/// projection on the line; when it does not (the robot is past the wall in the leader's
/// direction, a leader given) and past_walls_push_only_across is set, Fr keeps only its
/// part across the leader's heading. It is listed in `influential` with from_endpoint set
/// and counted in outside_influence_zone. `out` is overwritten; its storage is reused.
void compute_environment_force(const std::vector<LineSegment>& segments_robot,
                               const std::optional<LeaderView>& leader,
                               const EnvironmentForceOptions& options, EnvironmentForce* out);

}  // namespace formation
