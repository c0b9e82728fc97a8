// Environment forces (eq. 7-9): influence zones, repulsive and tangential parts, the
// corridor exception and saturation.
#include "formation/environment/environment_force.h"

#include <cmath>

#include <gtest/gtest.h>

#include "formation/common/angle.h"

namespace formation {
namespace {

LineSegment segment(Eigen::Vector2d start, Eigen::Vector2d end) {
  LineSegment s;
  s.start_m = start;
  s.end_m = end;
  s.point_count = 10;
  return s;
}

EnvironmentForceOptions unbounded() {
  EnvironmentForceOptions options;
  options.influence_zone_margin_m = 0.0;
  options.max_segment_force_N = options.max_environment_force_N = 1e9;
  return options;
}

TEST(InfluenceZone, ContainsTheRobotOnlyWhenItsProjectionFallsOnTheSegment) {
  EXPECT_TRUE(in_influence_zone(segment({1.0, -0.5}, {1.0, 0.5}), 0.0));
  EXPECT_TRUE(in_influence_zone(segment({1.0, 0.0}, {1.0, 0.5}), 0.0));   // at an end
  EXPECT_FALSE(in_influence_zone(segment({1.0, 0.2}, {1.0, 0.8}), 0.0));  // beside it
  EXPECT_FALSE(in_influence_zone(segment({-2.0, 1.0}, {-0.1, 1.0}), 0.0));
  // Orientation of the segment does not matter.
  EXPECT_TRUE(in_influence_zone(segment({1.0, 0.5}, {1.0, -0.5}), 0.0));
  // The margin widens the zone beyond the ends.
  EXPECT_TRUE(in_influence_zone(segment({1.0, 0.2}, {1.0, 0.8}), 0.25));
  EXPECT_FALSE(in_influence_zone(segment({1.0, 0.3}, {1.0, 0.8}), 0.25));
}

TEST(EnvironmentForce, SegmentsOutsideTheZoneAreDiscardedWithoutEndpointRepulsion) {
  EnvironmentForceOptions options = unbounded();
  options.endpoint_repulsion = false;
  EnvironmentForce force;
  compute_environment_force({segment({1.0, 0.2}, {1.0, 0.8})}, std::nullopt, options, &force);
  EXPECT_EQ(force.influential.size(), 0u);
  EXPECT_EQ(force.outside_influence_zone, 1u);
  EXPECT_EQ(force.total_robot_N, Eigen::Vector2d::Zero());
}

TEST(EnvironmentForce, BeyondItsEndAWallAlongTheHeadingPushesOffItsLineWithTheEndDistance) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  // A wall 0.5 m to the left whose seen part begins 0.3 m ahead of the robot's centre (a
  // forward laser sees no more of it): pushed right, k / d^2 with d from the nearer end.
  compute_environment_force({segment({0.3, 0.5}, {2.0, 0.5})}, std::nullopt, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_EQ(force.outside_influence_zone, 1u);
  EXPECT_TRUE(force.influential[0].from_endpoint);
  const double d2 = 0.3 * 0.3 + 0.5 * 0.5;
  EXPECT_NEAR(force.influential[0].distance_m, std::sqrt(d2), 1e-12);
  EXPECT_NEAR((force.total_robot_N - Eigen::Vector2d(0.0, -options.repulsion_gain_Nm2 / d2)).norm(), 0.0, 1e-9);
  // At the zone's edge the force is the paper's: continuous.
  compute_environment_force({segment({1e-9, 0.5}, {2.0, 0.5})}, std::nullopt, options, &force);
  EXPECT_NEAR(force.total_robot_N.y(), -options.repulsion_gain_Nm2 / 0.25, 1e-6);
  compute_environment_force({segment({-1e-9, 0.5}, {2.0, 0.5})}, std::nullopt, options, &force);
  EXPECT_NEAR(force.total_robot_N.y(), -options.repulsion_gain_Nm2 / 0.25, 1e-6);
}

// A funnel's wall at 45 degrees ahead and to the left, its seen part beginning beyond the
// foot of the robot's perpendicular, the leader beyond it in the narrow passage: pushed off
// the line and guided along it towards the leader with the same k / d^2 (d to the nearer
// end), so the sum points across the way, with no part pushing the robot back.
TEST(EnvironmentForce, BeyondItsEndAFunnelWallGuidesTowardsTheLeaderAsInsideItsZone) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  const Eigen::Vector2d start(0.6, 0.4), along = Eigen::Vector2d(1.0, -1.0).normalized();
  const LeaderView leader{{2.5, 0.0}, 0.0};
  compute_environment_force({segment(start, start + 0.5 * along)}, leader, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  const SegmentForce& f = force.influential[0];
  ASSERT_TRUE(f.from_endpoint);
  EXPECT_FALSE(f.corridor_exception);
  const double magnitude_N = options.repulsion_gain_Nm2 / start.squaredNorm();
  EXPECT_NEAR((f.tangential_robot_N - magnitude_N * along).norm(), 0.0, 1e-9);
  EXPECT_NEAR(f.repulsive_robot_N.norm(), magnitude_N, 1e-9);
  EXPECT_NEAR(force.total_robot_N.x(), 0.0, 1e-9);
  EXPECT_NEAR(force.total_robot_N.y(), -std::sqrt(2.0) * magnitude_N, 1e-9);
  // Under the corridor exception (a line along the leader's heading) no tangential part.
  compute_environment_force({segment({0.3, 0.5}, {2.0, 0.5})}, leader, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_TRUE(force.influential[0].corridor_exception);
  EXPECT_EQ(force.influential[0].tangential_robot_N, Eigen::Vector2d::Zero());
}

// A follower that has turned away from a door, along the cross wall beside it: the wall's
// seen part runs on ahead of it, away from the leader behind it (beyond the door). The
// wall's near end is not between the robot and the leader, so the wall pushes the robot off
// its line but does not guide it along the wall, away from the door.
TEST(EnvironmentForce, BeyondItsEndAWallLeadingAwayFromTheLeaderDoesNotGuide) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  const LeaderView leader{{-2.0, 0.3}, M_PI / 2.0};  // heading across the wall: no corridor exception
  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, leader, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  ASSERT_TRUE(force.influential[0].from_endpoint);
  EXPECT_FALSE(force.influential[0].corridor_exception);
  EXPECT_EQ(force.influential[0].tangential_robot_N, Eigen::Vector2d::Zero());
  const double d2 = 0.4 * 0.4 + 0.6 * 0.6;
  EXPECT_NEAR((force.total_robot_N - Eigen::Vector2d(0.0, -options.repulsion_gain_Nm2 / d2)).norm(), 0.0, 1e-9);
  // The leader ahead instead, beyond the wall's near end: guided towards it.
  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, LeaderView{{3.0, 0.3}, M_PI / 2.0}, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_NEAR(force.influential[0].tangential_robot_N.x(), options.repulsion_gain_Nm2 / d2, 1e-9);
}

// The same wall, with past_walls_push_only_across (a relieved follower): the leader's
// near end is not between the robot and the leader, so of Fr only the part across the
// leader's heading is left. With the leader heading along -x it is Fr itself, (0, -k/d^2);
// 30 degrees off -x, k/d^2 cos(30 deg) perpendicular to the heading; heading across the
// wall, nothing. Without a leader there is no "past": the whole push.
TEST(EnvironmentForce, BeyondItsEndAWallThePastRobotIsPushedOnlyAcrossTheLeadersHeading) {
  EnvironmentForceOptions options = unbounded();
  options.past_walls_push_only_across = true;
  EnvironmentForce force;
  const double d2 = 0.4 * 0.4 + 0.6 * 0.6;
  const double magnitude_N = options.repulsion_gain_Nm2 / d2;
  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, LeaderView{{-2.0, 0.3}, M_PI}, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  ASSERT_TRUE(force.influential[0].from_endpoint);
  EXPECT_EQ(force.influential[0].tangential_robot_N, Eigen::Vector2d::Zero());
  EXPECT_NEAR((force.total_robot_N - Eigen::Vector2d(0.0, -magnitude_N)).norm(), 0.0, 1e-9);

  const double heading_rad = M_PI - deg_to_rad(30.0);
  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, LeaderView{{-2.0, 0.3}, heading_rad}, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  const Eigen::Vector2d heading(std::cos(heading_rad), std::sin(heading_rad));
  EXPECT_NEAR(force.total_robot_N.dot(heading), 0.0, 1e-9);
  EXPECT_NEAR(force.total_robot_N.norm(), magnitude_N * std::cos(deg_to_rad(30.0)), 1e-9);
  EXPECT_LT(force.total_robot_N.y(), 0.0);  // still off the wall

  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, LeaderView{{-2.0, 0.3}, M_PI / 2.0}, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_NEAR(force.total_robot_N.norm(), 0.0, 1e-9);

  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, std::nullopt, options, &force);
  EXPECT_NEAR((force.total_robot_N - Eigen::Vector2d(0.0, -magnitude_N)).norm(), 0.0, 1e-9);

  // A wall leading on towards the leader (its near end between them) is not one the robot
  // is past: pushed off its line and guided along it, as without the option.
  compute_environment_force({segment({0.4, 0.6}, {1.4, 0.6})}, LeaderView{{3.0, 0.3}, M_PI / 2.0}, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_NEAR(force.influential[0].repulsive_robot_N.y(), -magnitude_N, 1e-9);
  EXPECT_NEAR(force.influential[0].tangential_robot_N.x(), magnitude_N, 1e-9);
}

TEST(EnvironmentForce, AWallAcrossTheWayBeyondItsEndDoesNotPushBack) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  // A wall 1 m ahead, across the heading, with a door: its jamb 0.5 m to the left. The
  // line is 90 degrees from the heading, past endpoint_max_angle_rad: nothing.
  compute_environment_force({segment({1.0, 0.5}, {1.0, 3.0})}, std::nullopt, options, &force);
  EXPECT_EQ(force.influential.size(), 0u);
  EXPECT_EQ(force.total_robot_N, Eigen::Vector2d::Zero());
  // At 60 degrees from the heading (within 70), it pushes off its line.
  const Eigen::Vector2d along(std::cos(deg_to_rad(60.0)), std::sin(deg_to_rad(60.0)));
  const Eigen::Vector2d start(0.5, 0.5);
  compute_environment_force({segment(start, start + 2.0 * along)}, std::nullopt, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  const Eigen::Vector2d normal_to_robot(-along.y(), along.x());  // the line's normal on the robot's side
  EXPECT_NEAR(force.total_robot_N.normalized().dot(normal_to_robot), 1.0, 1e-9);
  EXPECT_NEAR(force.total_robot_N.norm(), options.repulsion_gain_Nm2 / start.squaredNorm(), 1e-9);
}

TEST(EnvironmentForce, RepulsionIsKOverDSquaredAwayFromTheLine) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  // Wall 0.5 m to the left of the robot, running along x.
  compute_environment_force({segment({-1.0, 0.5}, {1.0, 0.5})}, std::nullopt, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_NEAR(force.influential[0].distance_m, 0.5, 1e-12);
  const Eigen::Vector2d expected(0.0, -options.repulsion_gain_Nm2 / 0.25);
  EXPECT_NEAR((force.influential[0].repulsive_robot_N - expected).norm(), 0.0, 1e-9);
  // No leader known: no tangential part.
  EXPECT_EQ(force.influential[0].tangential_robot_N, Eigen::Vector2d::Zero());
  EXPECT_NEAR((force.total_robot_N - expected).norm(), 0.0, 1e-9);
}

TEST(EnvironmentForce, DistanceIsToTheSupportingLineNotTheNearestPoint) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  // Oblique wall through (1, 0) at 45 degrees: line distance 1/sqrt(2).
  compute_environment_force({segment({0.5, -0.5}, {2.0, 1.0})}, std::nullopt, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_NEAR(force.influential[0].distance_m, 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(force.influential[0].repulsive_robot_N.norm(), options.repulsion_gain_Nm2 * 2.0, 1e-9);
  const Eigen::Vector2d outward = Eigen::Vector2d(-1.0, 1.0).normalized();
  EXPECT_NEAR(force.influential[0].repulsive_robot_N.normalized().dot(outward), 1.0, 1e-12);
}

TEST(EnvironmentForce, TangentialPartPointsAlongTheSegmentTowardsTheLeader) {
  const EnvironmentForceOptions options = unbounded();
  EnvironmentForce force;
  // Wall across the path 0.5 m ahead (along y); leader ahead and to the right, heading +x.
  const LeaderView leader{{2.0, -0.7}, 0.0};
  compute_environment_force({segment({0.5, 1.0}, {0.5, -1.0})}, leader, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  const SegmentForce& f = force.influential[0];
  EXPECT_FALSE(f.corridor_exception);
  const double magnitude = options.repulsion_gain_Nm2 / 0.25;
  EXPECT_NEAR((f.tangential_robot_N - Eigen::Vector2d(0.0, -magnitude)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((f.repulsive_robot_N - Eigen::Vector2d(-magnitude, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((force.total_robot_N - Eigen::Vector2d(-magnitude, -magnitude)).norm(), 0.0, 1e-9);
}

TEST(EnvironmentForce, CorridorExceptionDropsTheTangentialPartOfParallelWalls) {
  EnvironmentForceOptions options = unbounded();
  options.corridor_angle_threshold_rad = deg_to_rad(15.0);
  EnvironmentForce force;
  // Corridor wall along x at y = 0.6; the leader ahead, heading 10 degrees off the wall.
  const LeaderView leader{{2.0, 0.1}, deg_to_rad(10.0)};
  compute_environment_force({segment({-1.0, 0.6}, {1.5, 0.6})}, leader, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_TRUE(force.influential[0].corridor_exception);
  EXPECT_EQ(force.influential[0].tangential_robot_N, Eigen::Vector2d::Zero());
  // Beyond the threshold the tangential part is back.
  const LeaderView turned{{2.0, 0.1}, deg_to_rad(20.0)};
  compute_environment_force({segment({-1.0, 0.6}, {1.5, 0.6})}, turned, options, &force);
  EXPECT_FALSE(force.influential[0].corridor_exception);
  EXPECT_GT(force.influential[0].tangential_robot_N.x(), 0.0);
  // The threshold compares lines, not directions: a leader heading the other way too.
  const LeaderView reversed{{2.0, 0.1}, M_PI - deg_to_rad(5.0)};
  compute_environment_force({segment({-1.0, 0.6}, {1.5, 0.6})}, reversed, options, &force);
  EXPECT_TRUE(force.influential[0].corridor_exception);
}

TEST(EnvironmentForce, SegmentAndTotalForcesAreSaturated) {
  EnvironmentForceOptions options = unbounded();
  options.max_segment_force_N = 10.0;
  options.max_environment_force_N = 5.0;
  EnvironmentForce force;
  // A wall 5 cm to the left and one 0.3 m ahead: each far above the 10 N bound, and their
  // bounded sum (7.7 N) still above the 5 N bound of E_i.
  const std::vector<LineSegment> walls{segment({-1.0, 0.05}, {1.0, 0.05}),
                                       segment({0.3, -1.0}, {0.3, 1.0})};
  compute_environment_force(walls, LeaderView{{2.0, 0.0}, M_PI / 2.0}, options, &force);
  ASSERT_EQ(force.influential.size(), 2u);
  for (const SegmentForce& f : force.influential) {
    EXPECT_TRUE(f.saturated);
    EXPECT_NEAR((f.repulsive_robot_N + f.tangential_robot_N).norm(), 10.0, 1e-9);
  }
  EXPECT_TRUE(force.saturated);
  EXPECT_NEAR(force.total_robot_N.norm(), 5.0, 1e-9);
}

TEST(EnvironmentForce, RobotOnTheLineGetsABoundedPushNotInfinity) {
  EnvironmentForceOptions options;
  EnvironmentForce force;
  compute_environment_force({segment({-1.0, 0.0}, {1.0, 0.0})}, std::nullopt, options, &force);
  ASSERT_EQ(force.influential.size(), 1u);
  EXPECT_TRUE(force.total_robot_N.allFinite());
  EXPECT_NEAR(force.total_robot_N.norm(), options.max_segment_force_N, 1e-9);
}

TEST(EnvironmentForce, EqualWallsOnBothSidesCancel) {
  EnvironmentForce force;
  compute_environment_force({segment({-1.0, -0.6}, {1.0, -0.6}), segment({1.0, 0.6}, {-1.0, 0.6})},
                            LeaderView{{2.0, 0.0}, 0.0}, unbounded(), &force);
  EXPECT_NEAR(force.total_robot_N.norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace formation
