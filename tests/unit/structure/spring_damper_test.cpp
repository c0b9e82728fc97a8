// The virtual structure's forces (eq. 1-4) against their closed forms.
#include "formation/structure/spring_damper.h"

#include <cmath>

#include <gtest/gtest.h>

#include "formation/common/angle.h"

namespace formation {
namespace {

LinkEndpoint at(double x, double y, double vx = 0.0, double vy = 0.0) {
  return LinkEndpoint{{x, y}, {vx, vy}};
}

StructureGains unbounded_gains() {
  StructureGains gains;
  gains.max_link_force_N = 1e9;
  return gains;
}

TEST(LinearLink, ZeroAtRestDistance) {
  const StructureGains gains = unbounded_gains();
  const Eigen::Vector2d f = linear_link_force_world(at(0, 0), at(1.2, 0.9), 1.5, gains);
  EXPECT_NEAR(f.norm(), 0.0, 1e-12);
}

TEST(LinearLink, StretchedLinkPullsBackWithKsTimesExtensionAlongTheLink) {
  const StructureGains gains = unbounded_gains();
  // Rest 1.0 m, actual distance 5 m along (3, 4)/5: extension 4 m.
  const Eigen::Vector2d f = linear_link_force_world(at(0, 0), at(3, 4), 1.0, gains);
  const Eigen::Vector2d expected = gains.spring_stiffness_N_per_m * 4.0 * Eigen::Vector2d(0.6, 0.8);
  EXPECT_NEAR((f - expected).norm(), 0.0, 1e-9);
}

TEST(LinearLink, CompressedLinkPushesApart) {
  const StructureGains gains = unbounded_gains();
  const Eigen::Vector2d f = linear_link_force_world(at(0, 0), at(0.5, 0), 1.0, gains);
  EXPECT_NEAR(f.x(), -gains.spring_stiffness_N_per_m * 0.5, 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
}

TEST(LinearLink, DampingOpposesRelativeMotionAlongTheLink) {
  const StructureGains gains = unbounded_gains();
  // At rest length; the other robot moves away at 0.5 m/s, and sideways at 0.3 m/s.
  const Eigen::Vector2d f = linear_link_force_world(at(0, 0), at(2, 0, 0.5, 0.3), 2.0, gains);
  EXPECT_NEAR(f.x(), gains.link_damping_Ns_per_m * 0.5, 1e-9);
  // Sideways relative motion does not stretch the link and is not damped by it.
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // The force on self points along the other's relative velocity: it shrinks it.
  const Eigen::Vector2d relative_velocity(0.5, 0.3);
  EXPECT_GT(f.dot(relative_velocity), 0.0);
}

TEST(LinearLink, ForcesOnBothEndsAreOpposite) {
  const StructureGains gains = unbounded_gains();
  const LinkEndpoint a = at(0.3, -0.2, 0.1, 0.4), b = at(1.9, 1.1, -0.3, 0.2);
  const Eigen::Vector2d on_a = linear_link_force_world(a, b, 1.4, gains);
  const Eigen::Vector2d on_b = linear_link_force_world(b, a, 1.4, gains);
  EXPECT_NEAR((on_a + on_b).norm(), 0.0, 1e-12);
}

TEST(LinearLink, CoincidentRobotsGiveNoForce) {
  const Eigen::Vector2d f = linear_link_force_world(at(1, 1), at(1, 1), 1.0, unbounded_gains());
  EXPECT_EQ(f, Eigen::Vector2d::Zero());
}

TEST(TorsionalLink, ZeroAtRestAngle) {
  const StructureGains gains = unbounded_gains();
  const double rest = std::atan2(0.9, 1.2);
  EXPECT_NEAR(torsional_link_force_world(at(0, 0), at(1.2, 0.9), rest, 0.0, gains).norm(), 0.0, 1e-12);
}

TEST(TorsionalLink, MagnitudeIsKroDeltaOverDistanceAndPerpendicularToTheLink) {
  const StructureGains gains = unbounded_gains();
  const double d = 2.0, delta = 0.3;
  // Other robot at angle 0.3 rad from the rest angle 0, distance 2 m.
  const LinkEndpoint self = at(0, 0), other = at(d * std::cos(delta), d * std::sin(delta));
  const Eigen::Vector2d f = torsional_link_force_world(self, other, 0.0, 0.0, gains);
  EXPECT_NEAR(f.norm(), gains.torsional_stiffness_Nm_per_rad * delta / d, 1e-9);
  const Eigen::Vector2d du = (other.p_world_m - self.p_world_m).normalized();
  EXPECT_NEAR(f.dot(du), 0.0, 1e-12);
}

TEST(TorsionalLink, RestoresTheAngleAndCancelsBetweenTheEnds) {
  const StructureGains gains = unbounded_gains();
  // Other sits counter-clockwise of its rest direction (+x): +0.4 rad.
  const LinkEndpoint self = at(0, 0), other = at(std::cos(0.4), std::sin(0.4));
  const Eigen::Vector2d on_self = torsional_link_force_world(self, other, 0.0, 0.0, gains);
  // Seen from other, the rest direction is +pi.
  const Eigen::Vector2d on_other = torsional_link_force_world(other, self, M_PI, 0.0, gains);
  EXPECT_NEAR((on_self + on_other).norm(), 0.0, 1e-12);
  // Moving each end a little along its force turns the link back towards 0.
  const Eigen::Vector2d moved = (other.p_world_m + 1e-3 * on_other) - (self.p_world_m + 1e-3 * on_self);
  EXPECT_LT(std::atan2(moved.y(), moved.x()), 0.4);
}

TEST(TorsionalLink, AngleIsMeasuredFromTheReferenceHeading) {
  const StructureGains gains = unbounded_gains();
  // Leader heading pi/2: a robot straight "behind" in the leader frame (rest angle pi,
  // vector from self to other along -x in leader frame) is at world direction -y.
  const Eigen::Vector2d f =
      torsional_link_force_world(at(0, 0), at(0, -1.0), M_PI, M_PI / 2.0, gains);
  EXPECT_NEAR(f.norm(), 0.0, 1e-12);
}

TEST(TorsionalLink, AngleErrorIsWrapped) {
  const StructureGains gains = unbounded_gains();
  // theta = +179 deg, rest = -179 deg: the error is -2 deg, not +358 deg.
  const double theta = deg_to_rad(179.0);
  const Eigen::Vector2d f =
      torsional_link_force_world(at(0, 0), at(std::cos(theta), std::sin(theta)), deg_to_rad(-179.0), 0.0, gains);
  EXPECT_NEAR(f.norm(), gains.torsional_stiffness_Nm_per_rad * deg_to_rad(2.0), 1e-9);
}

TEST(BodyDamping, OpposesTheRobotsVelocity) {
  StructureGains gains;
  const Eigen::Vector2d v(0.4, -0.3);
  const Eigen::Vector2d d = body_damping_force_world(v, gains);
  EXPECT_NEAR((d + gains.body_damping_Ns_per_m * v).norm(), 0.0, 1e-12);
  EXPECT_LT(d.dot(v), 0.0);
}

FormationSpec triangle() {
  FormationSpec spec;
  spec.robot_names = {"leader", "left", "right"};
  spec.leader = 0;
  const std::vector<Eigen::Vector2d> shape{{0, 0}, {-1.2, 0.9}, {-1.2, -0.9}};
  spec.linear_links = {{0, 1, rest_distance_from_shape(shape, 0, 1)},
                       {0, 2, rest_distance_from_shape(shape, 0, 2)},
                       {1, 2, rest_distance_from_shape(shape, 1, 2)}};
  spec.torsional_links = {{0, 1, rest_angle_from_shape(shape, 0, 1)},
                          {0, 2, rest_angle_from_shape(shape, 0, 2)}};
  return spec;
}

TEST(StructureForce, ZeroForEveryRobotAtTheRestShapeWhateverTheLeadersPose) {
  const FormationSpec spec = triangle();
  const std::vector<Eigen::Vector2d> shape{{0, 0}, {-1.2, 0.9}, {-1.2, -0.9}};
  const Pose2 T_world_leader{{3.0, -2.0}, 0.7};
  std::vector<std::optional<LinkEndpoint>> endpoints;
  for (const auto& offset : shape) endpoints.push_back(LinkEndpoint{T_world_leader.transform_point(offset), Eigen::Vector2d::Zero()});
  StructureForce force;
  for (RobotIndex k = 0; k < 3; ++k) {
    compute_structure_force(spec, StructureGains{}, k, endpoints, T_world_leader.heading_rad, &force);
    EXPECT_NEAR(force.total_world_N.norm(), 0.0, 1e-9) << "robot " << k;
  }
}

TEST(StructureForce, SumsOverLinksAndTheTeamFeelsNoNetForce) {
  const FormationSpec spec = triangle();
  std::vector<std::optional<LinkEndpoint>> endpoints{at(0.2, 0.1, 0.3, 0), at(-1.5, 1.2, 0, 0.1),
                                                     at(-0.9, -0.5, 0.2, -0.1)};
  Eigen::Vector2d team = Eigen::Vector2d::Zero();
  StructureForce force;
  for (RobotIndex k = 0; k < 3; ++k) {
    compute_structure_force(spec, unbounded_gains(), k, endpoints, 0.25, &force);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const LinkForce& link : force.links) sum += link.force_world_N;
    EXPECT_NEAR((sum - force.total_world_N).norm(), 0.0, 1e-12);
    team += force.total_world_N;
  }
  // Every link acts equally and oppositely on its ends (Newton's third law).
  EXPECT_NEAR(team.norm(), 0.0, 1e-9);
  compute_structure_force(spec, unbounded_gains(), 0, endpoints, 0.25, &force);
  EXPECT_EQ(force.links.size(), 4u);  // leader: two linear and two torsional links
}

TEST(StructureForce, EachLinkIsSaturated) {
  FormationSpec spec = triangle();
  StructureGains gains;
  gains.max_link_force_N = 5.0;
  std::vector<std::optional<LinkEndpoint>> endpoints{at(0, 0), at(-10, 10), at(-1.2, -0.9)};
  StructureForce force;
  compute_structure_force(spec, gains, 1, endpoints, 0.0, &force);
  bool any_saturated = false;
  for (const LinkForce& link : force.links) {
    EXPECT_LE(link.force_world_N.norm(), 5.0 + 1e-12);
    any_saturated |= link.saturated;
  }
  EXPECT_TRUE(any_saturated);
}

TEST(StructureForce, MissingTeammatesAndUnknownReferenceSkipLinks) {
  const FormationSpec spec = triangle();
  std::vector<std::optional<LinkEndpoint>> endpoints{at(0, 0), at(-1.2, 0.9), std::nullopt};
  StructureForce force;
  compute_structure_force(spec, StructureGains{}, 0, endpoints, std::nullopt, &force);
  ASSERT_EQ(force.links.size(), 1u);  // only the linear link to robot 1
  EXPECT_EQ(force.links[0].kind, LinkForce::Kind::kLinear);
  EXPECT_EQ(force.links[0].other, 1u);
}

}  // namespace
}  // namespace formation
