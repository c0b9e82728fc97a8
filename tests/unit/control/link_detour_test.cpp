// A stalled follower's link whose straight line is blocked pulls along the teammate's
// trail, as far as the way through the trail is long; a clear line, or a follower that is
// not stalled, keeps the paper's straight link.
#include "formation/control/link_detour.h"

#include <cmath>

#include <gtest/gtest.h>

namespace formation {
namespace {

// Robot 0 (this one) at the world's origin, linked to robot 1.
FormationSpec pair() {
  FormationSpec spec;
  spec.robot_names = {"self", "mate"};
  spec.leader = 1;
  spec.linear_links = {{0, 1, 1.0}};
  return spec;
}

LinkDetourOptions options() {
  LinkDetourOptions o;
  o.trail_spacing_m = 0.05;
  o.trail_length_m = 10.0;
  return o;
}

// A wall along x = 1 from y = -1 to y = 0.5, as returns 2 cm apart (robot frame = world).
std::vector<Eigen::Vector2d> wall() {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 75; ++i) points.emplace_back(1.0, -1.0 + 0.02 * i);
  return points;
}

std::vector<std::optional<LinkEndpoint>> endpoints_with_mate_at(const Eigen::Vector2d& mate_m) {
  return {LinkEndpoint{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}, LinkEndpoint{mate_m, {0.3, 0.0}}};
}

// The mate's way: along y = 1 from x = 0 to x = 2, then down to (2, 0), behind the wall.
std::vector<Eigen::Vector2d> mate_way() {
  std::vector<Eigen::Vector2d> way;
  for (int i = 0; i <= 20; ++i) way.emplace_back(0.1 * i, 1.0);
  for (int i = 1; i <= 10; ++i) way.emplace_back(2.0, 1.0 - 0.1 * i);
  return way;
}

void walk_the_mate(LinkDetour* detour, bool stalled, std::vector<std::optional<LinkEndpoint>>* seen,
                   std::vector<bool>* detoured) {
  for (const Eigen::Vector2d& p : mate_way()) {
    detour->apply(endpoints_with_mate_at(p), Pose2{}, wall(), stalled, seen, detoured);
  }
}

TEST(LinkDetour, AStalledFollowersBlockedLinkSeesTheMateThroughTheNewestClearPointOfItsTrail) {
  LinkDetour detour(options(), pair(), 0, Footprint{0.51, 0.50});
  std::vector<std::optional<LinkEndpoint>> seen;
  std::vector<bool> detoured;
  walk_the_mate(&detour, true, &seen, &detoured);
  ASSERT_TRUE(detoured[1]);
  EXPECT_FALSE(detoured[0]);
  // The newest trail point whose line passes the wall's end (1, 0.5) by the footprint's
  // inscribed radius, 0.25 m: (1.2, 1.0), 0.256 m off; (1.3, 1.0) is 0.213 m off.
  const Eigen::Vector2d via(1.2, 1.0);
  const double way_m = via.norm() + 0.8 + 1.0;  // to it, along y = 1 to x = 2, down to the mate
  const Eigen::Vector2d expected = via * (way_m / via.norm());
  EXPECT_NEAR(seen[1]->p_world_m.x(), expected.x(), 1e-9);
  EXPECT_NEAR(seen[1]->p_world_m.y(), expected.y(), 1e-9);
  EXPECT_EQ(seen[1]->v_world_mps, Eigen::Vector2d(0.3, 0.0));  // the mate's own velocity
  EXPECT_EQ(seen[0]->p_world_m, Eigen::Vector2d::Zero());
}

TEST(LinkDetour, AFollowerThatIsNotStalledKeepsTheStraightLink) {
  LinkDetour detour(options(), pair(), 0, Footprint{0.51, 0.50});
  std::vector<std::optional<LinkEndpoint>> seen;
  std::vector<bool> detoured;
  walk_the_mate(&detour, false, &seen, &detoured);
  EXPECT_FALSE(detoured[1]);
  EXPECT_EQ(seen[1]->p_world_m, mate_way().back());  // as the radio gave it
}

TEST(LinkDetour, OffItKeepsTheStraightLink) {
  LinkDetourOptions off = options();
  off.enabled = false;
  LinkDetour detour(off, pair(), 0, Footprint{0.51, 0.50});
  std::vector<std::optional<LinkEndpoint>> seen;
  std::vector<bool> detoured;
  walk_the_mate(&detour, true, &seen, &detoured);
  EXPECT_FALSE(detoured[1]);
  EXPECT_EQ(seen[1]->p_world_m, mate_way().back());  // as the radio gave it
}

TEST(LinkDetour, AClearLineAndReturnsOnTheMateItselfKeepTheStraightLink) {
  LinkDetour detour(options(), pair(), 0, Footprint{0.51, 0.50});
  std::vector<std::optional<LinkEndpoint>> seen;
  std::vector<bool> detoured;
  // The mate 2 m ahead; the laser sees its rear, 0.3 m short of its centre; a wall beside the
  // way 0.3 m off, outside the inscribed radius.
  std::vector<Eigen::Vector2d> points = {{1.7, -0.1}, {1.7, 0.0}, {1.7, 0.1}};
  for (int i = 0; i <= 20; ++i) points.emplace_back(0.1 * i, 0.3);
  detour.apply(endpoints_with_mate_at({2.0, 0.0}), Pose2{}, points, true, &seen, &detoured);
  EXPECT_FALSE(detoured[1]);
  EXPECT_EQ(seen[1]->p_world_m, Eigen::Vector2d(2.0, 0.0));
}

TEST(LinkDetour, WithNoClearPointOnTheTrailTheLinkStaysStraight) {
  LinkDetourOptions short_trail = options();
  short_trail.trail_length_m = 0.5;  // forgets the mate's way along y = 1
  LinkDetour detour(short_trail, pair(), 0, Footprint{0.51, 0.50});
  std::vector<std::optional<LinkEndpoint>> seen;
  std::vector<bool> detoured;
  walk_the_mate(&detour, true, &seen, &detoured);
  EXPECT_FALSE(detoured[1]);
  EXPECT_EQ(seen[1]->p_world_m, mate_way().back());  // as the radio gave it
}

// In the robot's own frame: the same wall and trail seen by a robot turned a quarter turn
// give the same world endpoint.
TEST(LinkDetour, ObstaclesAreTakenInTheRobotsFrame) {
  LinkDetour detour(options(), pair(), 0, Footprint{0.51, 0.50});
  std::vector<std::optional<LinkEndpoint>> seen;
  std::vector<bool> detoured;
  const Pose2 T_world_robot{{0.0, 0.0}, M_PI / 2.0};
  std::vector<Eigen::Vector2d> wall_robot;
  for (const Eigen::Vector2d& p : wall()) wall_robot.push_back(T_world_robot.inverse_transform_point(p));
  for (const Eigen::Vector2d& p : mate_way()) {
    detour.apply(endpoints_with_mate_at(p), T_world_robot, wall_robot, true, &seen, &detoured);
  }
  ASSERT_TRUE(detoured[1]);
  const Eigen::Vector2d via(1.2, 1.0);
  const Eigen::Vector2d expected = via * ((via.norm() + 1.8) / via.norm());
  EXPECT_NEAR((seen[1]->p_world_m - expected).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace formation
