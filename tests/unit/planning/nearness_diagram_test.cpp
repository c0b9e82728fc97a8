// The Nearness Diagram: one synthetic scan per situation, and safety on random clutter.
#include "formation/planning/nearness_diagram.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "formation/common/angle.h"
#include "formation/environment/scan_points.h"
#include "harness/sim/segment_world.h"

namespace formation {
namespace {

constexpr double kToleranceRad = 3.0 * M_PI / 180.0;

// The returns of a 181-beam, 180-degree SICK scan from the origin, facing +x.
std::vector<Eigen::Vector2d> scan_points(const harness::SegmentWorld& world) {
  ScanPoints points;
  extract_scan_points(world.scan(Pose2{}, harness::LaserSpec{}, 0.0), 100.0, &points);
  return points.points_robot_m;
}

TEST(NearnessDiagram, HighSafetyGoalInRegion) {
  NearnessDiagram nd(NearnessDiagramOptions{});
  const NdMotion m = nd.step(scan_points(harness::SegmentWorld({{{3.0, -5.0}, {3.0, 5.0}}})), {2.0, 1.0});
  EXPECT_EQ(m.situation, NdSituation::kHighSafetyGoalInRegion);
  EXPECT_NEAR(m.direction_rad, std::atan2(1.0, 2.0), kToleranceRad);
  EXPECT_GT(m.speed_fraction, 0.5);
}

TEST(NearnessDiagram, HighSafetyNarrowRegionGoesThroughTheMiddleOfADoor) {
  NearnessDiagram nd(NearnessDiagramOptions{});
  // A wall 2 m ahead with a 1 m door centred at y = 1.5; the goal behind the wall.
  const harness::SegmentWorld world({{{2.0, -5.0}, {2.0, 1.0}}, {{2.0, 2.0}, {2.0, 5.0}}});
  const NdMotion m = nd.step(scan_points(world), {5.0, 0.0});
  EXPECT_EQ(m.situation, NdSituation::kHighSafetyNarrowRegion);
  EXPECT_NEAR(m.direction_rad, std::atan2(1.5, 2.0), kToleranceRad);
}

TEST(NearnessDiagram, HighSafetyWideRegionPassesTheEdgeAtAClearance) {
  const NearnessDiagramOptions options;
  NearnessDiagram nd(options);
  // A wall 2 m ahead ending at (2, -1); the goal behind it: ND passes the wall's end at
  // atan((discontinuity / 2 + security distance) / distance) beyond it.
  const harness::SegmentWorld world({{{2.0, -1.0}, {2.0, 3.0}}});
  const NdMotion m = nd.step(scan_points(world), {5.0, 1.0});
  EXPECT_EQ(m.situation, NdSituation::kHighSafetyWideRegion);
  const Eigen::Vector2d edge(2.0, -1.0);
  const double expected = std::atan2(edge.y(), edge.x()) -
                          std::atan2(0.5 * options.discontinuity_m + options.security_distance_m, edge.norm());
  EXPECT_NEAR(m.direction_rad, expected, kToleranceRad);
}

TEST(NearnessDiagram, LowSafetyOneSideTurnsAwayInProportion) {
  const NearnessDiagramOptions options;
  NearnessDiagram nd(options);
  // A wall along the robot at y = 0.45: 0.2 m from its side, half the security distance.
  const NdMotion m = nd.step(scan_points(harness::SegmentWorld({{{-3.0, 0.45}, {5.0, 0.45}}})), {3.0, 0.0});
  EXPECT_EQ(m.situation, NdSituation::kLowSafetyOneSide);
  // Goal direction 0, away from the wall -90 degrees, blended half and half.
  const double ratio = (0.45 - (0.5 * options.footprint.width_m)) / options.security_distance_m;
  EXPECT_NEAR(m.direction_rad, (1.0 - ratio) * (-M_PI / 2.0), kToleranceRad);
  EXPECT_NEAR(m.speed_fraction, ratio * (1.0 - std::abs(m.direction_rad) / (M_PI / 2.0)), 0.02);
}

TEST(NearnessDiagram, LowSafetyTwoSidesSteersAwayFromTheNearerWall) {
  const NearnessDiagramOptions options;
  NearnessDiagram nd(options);
  const harness::SegmentWorld corridor({{{-3.0, 0.45}, {5.0, 0.45}}, {{-3.0, -0.5}, {5.0, -0.5}}});
  const NdMotion m = nd.step(scan_points(corridor), {3.0, 0.0});
  EXPECT_EQ(m.situation, NdSituation::kLowSafetyTwoSides);
  const double left = (0.45 - (0.5 * options.footprint.width_m)) / options.security_distance_m;
  const double right = (0.5 - (0.5 * options.footprint.width_m)) / options.security_distance_m;
  EXPECT_NEAR(m.direction_rad, (left - right) / (left + right) * (M_PI / 2.0), kToleranceRad);
  EXPECT_LT(m.direction_rad, 0.0);  // away from the nearer, left wall
}

TEST(NearnessDiagram, EnclosedRobotHasNoWay) {
  NearnessDiagram nd(NearnessDiagramOptions{});
  // A ring of points all around, 1 m away, with no gap wide enough.
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 360; ++k) ring.emplace_back(std::cos(k * M_PI / 180.0), std::sin(k * M_PI / 180.0));
  const NdMotion m = nd.step(ring, {3.0, 0.0});
  EXPECT_EQ(m.situation, NdSituation::kNoWay);
  EXPECT_EQ(m.speed_fraction, 0.0);
}

TEST(NearnessDiagram, NeverDrivesIntoAnObstacleInsideTheSecurityDistance) {
  const NearnessDiagramOptions options;
  NearnessDiagram nd(options);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> x(-1.0, 4.0), y(-2.5, 2.5), size(0.1, 0.8), goal_y(-3.0, 3.0);
  int moving = 0, emergency_stops = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<harness::Wall> walls;
    for (int b = 0; b < 8; ++b) {
      const double cx = x(rng), cy = y(rng), s = size(rng);
      // Boxes that overlap the footprint (with 5 cm to spare) would be a collision already.
      if (cx < (0.5 * options.footprint.length_m) + 0.05 && cx + s > -(0.5 * options.footprint.length_m) - 0.05 && cy < (0.5 * options.footprint.width_m) + 0.05 &&
          cy + s > -(0.5 * options.footprint.width_m) - 0.05) {
        continue;
      }
      for (const harness::Wall& w : harness::block_walls(cx, cy, cx + s, cy + s)) walls.push_back(w);
    }
    const NdMotion m = nd.step(scan_points(harness::SegmentWorld(walls)), {5.0, goal_y(rng)});
    emergency_stops += m.emergency_stop;
    if (m.speed_fraction <= 0.0) continue;
    ++moving;
    // Driving straight along the chosen direction, the footprint meets nothing within the
    // security distance.
    const Eigen::Vector2d along(std::cos(m.direction_rad), std::sin(m.direction_rad));
    const Eigen::Vector2d across(-along.y(), along.x());
    const double reach = nd.footprint_extent_m(nd.sector_of(m.direction_rad)) + options.security_distance_m;
    for (const Eigen::Vector2d& p : scan_points(harness::SegmentWorld(walls))) {
      const double ahead = p.dot(along);
      ASSERT_FALSE(ahead > 0.0 && ahead < reach && std::abs(p.dot(across)) < (0.5 * options.footprint.width_m))
          << "trial " << trial << " direction " << rad_to_deg(m.direction_rad) << " " << to_string(m.situation);
    }
  }
  EXPECT_GT(moving, 250);  // most scenes leave a way to move
  // The emergency stop is a backstop: the chosen directions are safe by themselves.
  EXPECT_LT(emergency_stops, 25);
}

}  // namespace
}  // namespace formation
