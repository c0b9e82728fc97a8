// The free arc length behind the braking-distance limit, against the geometry of a
// rectangle driven along a circle.
#include "formation/control/free_arc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "formation/common/angle.h"
#include "formation/common/pose2.h"

namespace formation {
namespace {

constexpr double kStep_m = 0.005;
constexpr double kHorizon_m = 3.0;

// A point on the centre's own arc, s0 along it: in the frame of the footprint placed s
// along the arc it lies at angle phi = k (s0 - s) round the circle, x = sin(phi) / k ahead
// of the centre, so the front edge (x = L/2) meets it at s = s0 - asin(k L/2) / k.
// The pose along an arc: a quarter circle of 2 m radius to the left ends at (2, 2) facing
// left; two pieces of an arc, backwards or forwards, make the whole; curvature 0 is straight.
TEST(FreeArc, PoseAlongAnArcComposes) {
  const Pose2 quarter = pose_along_arc(0.5, M_PI);
  EXPECT_NEAR(quarter.translation_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(quarter.translation_m.y(), 2.0, 1e-12);
  EXPECT_NEAR(quarter.heading_rad, M_PI / 2.0, 1e-12);
  for (const double k : {-2.0, 0.7}) {
    const Pose2 whole = pose_along_arc(k, -0.5);
    const Pose2 pieces = pose_along_arc(k, -0.2).compose(pose_along_arc(k, -0.3));
    EXPECT_NEAR((whole.translation_m - pieces.translation_m).norm(), 0.0, 1e-12) << k;
    EXPECT_NEAR(whole.heading_rad, pieces.heading_rad, 1e-12) << k;
  }
  const Pose2 straight = pose_along_arc(0.0, -0.4);
  EXPECT_EQ(straight.translation_m, Eigen::Vector2d(-0.4, 0.0));
  EXPECT_EQ(straight.heading_rad, 0.0);
}

TEST(FreeArc, APointOnTheCentresArcIsMetByTheFrontEdge) {
  const Footprint footprint{0.51, 0.50};
  for (const double k : {0.5, -0.5, 1.5, -2.0}) {
    const double s0_m = 1.2;
    const Eigen::Vector2d on_arc(std::sin(k * s0_m) / k, (1.0 - std::cos(k * s0_m)) / k);
    const double expected_m = s0_m - std::asin(k * 0.255) / k;
    const double free_m = free_arc_length_m({on_arc}, k, footprint, kHorizon_m, kStep_m);
    EXPECT_LE(free_m, expected_m) << "k " << k;
    EXPECT_GT(free_m, expected_m - kStep_m) << "k " << k;
  }
}

TEST(FreeArc, StraightAheadIsExactAndIgnoresPointsBesideOrBehind) {
  const Footprint footprint{0.51, 0.50};
  const std::vector<Eigen::Vector2d> points = {{1.0, 0.26}, {-0.5, 0.0}, {0.8, -0.25}};
  EXPECT_NEAR(free_arc_length_m(points, 0.0, footprint, kHorizon_m, kStep_m), 0.8 - 0.255, 1e-12);
  EXPECT_TRUE(std::isinf(free_arc_length_m({{1.0, 0.26}}, 0.0, footprint, kHorizon_m, kStep_m)));
  // Beyond the horizon nothing is reached.
  EXPECT_TRUE(std::isinf(free_arc_length_m({{5.0, 0.0}}, 0.0, footprint, kHorizon_m, kStep_m)));
}

// The outer front corner of a footprint turning with radius R round the centre of the
// turn sweeps out to sqrt((R + W/2)^2 + (L/2)^2): a point just outside that circle is never
// reached, one just inside it is, and the inner side sweeps in to R - W/2.
TEST(FreeArc, TheSweptAnnulusBoundsWhatATurnReaches) {
  const Footprint footprint{0.51, 0.50};
  const double k = -1.0;  // turning right round (0, -1)
  const Eigen::Vector2d centre(0.0, -1.0);
  const double outer_m = std::hypot(1.0 + 0.25, 0.255), inner_m = 1.0 - 0.25;
  // Points a quarter turn on, at the right distances from the turn's centre.
  const Eigen::Vector2d quarter(1.0, 0.0);
  EXPECT_TRUE(std::isinf(free_arc_length_m({centre + quarter * (outer_m + 0.01)}, k, footprint, kHorizon_m, kStep_m)));
  EXPECT_TRUE(std::isfinite(free_arc_length_m({centre + quarter * (outer_m - 0.01)}, k, footprint, kHorizon_m, kStep_m)));
  EXPECT_TRUE(std::isfinite(free_arc_length_m({centre + quarter * (inner_m + 0.01)}, k, footprint, kHorizon_m, kStep_m)));
  EXPECT_TRUE(std::isinf(free_arc_length_m({centre + quarter * (inner_m - 0.01)}, k, footprint, kHorizon_m, kStep_m)));
}

// Turning in place by theta to the left, a point at (0, r) lies at (r sin theta, r cos theta)
// in the turned footprint's frame: covered once r cos theta <= W/2, at theta = acos(W / 2r),
// while r sin theta <= L/2 holds, that is for r within the corners' circle.
TEST(FreeTurn, APointBesideTheRobotIsReachedWhenACornerSwingsRoundToIt) {
  const Footprint footprint{0.51, 0.50};
  const double step = 0.001;
  for (const double r : {0.30, 0.33, 0.35}) {
    const double expected = std::acos(0.25 / r);
    const double left = free_turn_angle_rad({{0.0, r}}, 1.0, footprint, M_PI, step, 0.0);
    EXPECT_LE(left, expected) << r;
    EXPECT_GT(left, expected - step) << r;
    // By symmetry the right turn swings the rear corner round to it through the same angle.
    EXPECT_NEAR(free_turn_angle_rad({{0.0, r}}, -1.0, footprint, M_PI, step, 0.0), left, step) << r;
  }
  // Beyond the corners' circle, sqrt(0.255^2 + 0.25^2) = 0.357 m, no turn reaches it.
  EXPECT_TRUE(std::isinf(free_turn_angle_rad({{0.0, 0.36}}, 1.0, footprint, M_PI, step, 0.0)));
  EXPECT_EQ(free_turn_angle_rad({{0.1, 0.1}}, 1.0, footprint, M_PI, step, 0.0), 0.0);
}

// Just beyond the corners' circle, within beyond_corners_m of it, a point stops the turn
// once a corner's bearing reaches its bearing: a point at bearing b between the front left
// corner's bearing c = atan2(W/2, L/2) and the rear left one's, pi - c, is reached turning
// left by the front left corner after b - c, and turning right by the rear left corner
// after pi - c - b.
TEST(FreeTurn, APointJustBeyondTheCornersCircleIsReachedWhenACornersBearingReachesIt) {
  const Footprint footprint{0.51, 0.50};
  const double step = 0.001, margin_m = 0.015;
  const double corner_rad = std::atan2(0.25, 0.255);
  const double r = 0.36;  // 3 mm beyond the 0.357 m circle
  for (const double bearing_deg : {50.0, 60.0, 90.0}) {
    const double b = deg_to_rad(bearing_deg);
    const Eigen::Vector2d p(r * std::cos(b), r * std::sin(b));
    const double left = free_turn_angle_rad({p}, 1.0, footprint, M_PI, step, margin_m);
    EXPECT_LE(left, b - corner_rad) << bearing_deg;
    EXPECT_GT(left, b - corner_rad - step) << bearing_deg;
    const double expected_right = M_PI - corner_rad - b;
    const double right = free_turn_angle_rad({p}, -1.0, footprint, M_PI, step, margin_m);
    EXPECT_LE(right, expected_right) << bearing_deg;
    EXPECT_GT(right, expected_right - step) << bearing_deg;
    // With no margin, or farther out than it, no turn reaches it.
    EXPECT_TRUE(std::isinf(free_turn_angle_rad({p}, 1.0, footprint, M_PI, step, 0.0))) << bearing_deg;
    const Eigen::Vector2d far = p * ((0.357 + margin_m + 0.002) / r);
    EXPECT_TRUE(std::isinf(free_turn_angle_rad({far}, 1.0, footprint, M_PI, step, margin_m))) << bearing_deg;
  }
  // Beyond the horizon: not reached. Less than a step ahead of a corner: no room at all.
  const Eigen::Vector2d at_120(r * std::cos(deg_to_rad(120.0)), r * std::sin(deg_to_rad(120.0)));
  EXPECT_TRUE(std::isinf(free_turn_angle_rad({at_120}, 1.0, footprint, deg_to_rad(10.0), step, margin_m)));
  const double by_corner_rad = corner_rad + 0.5 * step;
  const Eigen::Vector2d by_corner(r * std::cos(by_corner_rad), r * std::sin(by_corner_rad));
  EXPECT_EQ(free_turn_angle_rad({by_corner}, 1.0, footprint, M_PI, step, margin_m), 0.0);
  // Inside the circle the margin changes nothing: the footprint's own sweep decides.
  EXPECT_EQ(free_turn_angle_rad({{0.0, 0.33}}, 1.0, footprint, M_PI, step, margin_m),
            free_turn_angle_rad({{0.0, 0.33}}, 1.0, footprint, M_PI, step, 0.0));
}

// Against an independent sweep: the footprint placed at fine steps along the arc, every
// point round the robot tested by the footprint's own covers(). On tight arcs the corner
// outside the turn swings out beside and behind the centre, and reaches points there. The
// steps may miss a contact that only grazes a corner, so the sweep that must be met is that
// of the footprint 1 cm smaller all round; the full one bounds what is reached at all.
TEST(FreeArc, MatchesABruteForceSweepForPointsAllRoundTheRobot) {
  const Footprint footprint{0.51, 0.50}, inner{0.49, 0.48};
  const double horizon_m = 1.5, fine_m = 0.0005;
  const auto first_contact_m = [&](const Footprint& body, double k, const Eigen::Vector2d& p) {
    for (double s_m = 0.0; s_m <= horizon_m; s_m += fine_m) {
      const Pose2 T_start_robot{{std::sin(k * s_m) / k, (1.0 - std::cos(k * s_m)) / k}, k * s_m};
      if (body.covers(T_start_robot.inverse_transform_point(p))) return s_m;
    }
    return std::numeric_limits<double>::infinity();
  };
  std::size_t behind_reached = 0;
  for (const double k : {-4.0, -2.0, -0.7, 0.7, 2.0, 4.0}) {
    for (double x = -0.8; x <= 0.8; x += 0.07) {
      for (double y = -0.8; y <= 0.8; y += 0.07) {
        const Eigen::Vector2d p(x, y);
        if (footprint.covers(p)) continue;
        const double full_m = first_contact_m(footprint, k, p), inner_m = first_contact_m(inner, k, p);
        const double free_m = free_arc_length_m({p}, k, footprint, horizon_m, kStep_m);
        if (std::isinf(full_m)) {
          EXPECT_TRUE(std::isinf(free_m)) << k << " " << x << " " << y;
        }
        if (std::isfinite(inner_m)) {
          EXPECT_LE(free_m, inner_m + 1e-9) << k << " " << x << " " << y;
          behind_reached += x <= 0.0;
        }
        if (std::isfinite(free_m)) {
          EXPECT_GT(free_m, full_m - kStep_m - fine_m) << k << " " << x << " " << y;
        }
      }
    }
  }
  EXPECT_GT(behind_reached, 10u);  // the tight arcs' outer corners do reach them
}

TEST(FreeArc, APointUnderTheFootprintLeavesNoRoom) {
  const Footprint footprint{0.51, 0.50};
  EXPECT_EQ(free_arc_length_m({{0.2, 0.1}}, 0.8, footprint, kHorizon_m, kStep_m), 0.0);
}

// The answer by definition: every step of the arc tested in turn, each point from the
// first step on. free_arc_length_m tests only the steps near each point; it must give the
// same answer to the bit.
double free_arc_length_every_step_m(const std::vector<Eigen::Vector2d>& points, double k, const Footprint& footprint,
                                    double horizon_m, double step_m) {
  const int steps = static_cast<int>(std::ceil(horizon_m / step_m));
  double free_m = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : points) {
    if (p.x() <= 0.0 && footprint.covers(p)) continue;
    for (int i = 0; i <= steps; ++i) {
      if ((i - 1) * step_m >= free_m) break;
      const double s_m = std::min(horizon_m, i * step_m);
      const double c = std::cos(k * s_m), sn = std::sin(k * s_m);
      const Eigen::Vector2d d = p - Eigen::Vector2d(sn / k, (1.0 - c) / k);
      if (footprint.covers({c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()})) {
        free_m = i == 0 ? 0.0 : std::min(horizon_m, (i - 1) * step_m);
        break;
      }
    }
  }
  return free_m;
}

TEST(FreeArc, TestingOnlyTheStepsNearEachPointGivesTheAnswerOfTestingEveryStep) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coordinate_m(-2.5, 2.5), unit(0.0, 1.0);
  int reached = 0, cases = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Footprint footprint{0.3 + 0.5 * unit(rng), 0.3 + 0.5 * unit(rng)};
    // Curvatures from nearly straight to turning on the spot (radius 5 cm), both ways.
    const double k = (unit(rng) < 0.5 ? -1.0 : 1.0) * std::exp(std::log(2e-3) + unit(rng) * std::log(20.0 / 2e-3));
    const double horizon_m = trial % 3 == 0 ? 1.5 : 0.2 + 3.0 * unit(rng);
    const double step_m = trial % 3 == 0 ? 0.02 : 0.005 + 0.05 * unit(rng);
    std::vector<Eigen::Vector2d> points(1 + trial % 40);
    for (Eigen::Vector2d& p : points) p = {coordinate_m(rng), coordinate_m(rng)};
    if (std::abs(k) < 1e-3) continue;  // straight: the exact strip rule, not the steps
    const double expected_m = free_arc_length_every_step_m(points, k, footprint, horizon_m, step_m);
    const double free_m = free_arc_length_m(points, k, footprint, horizon_m, step_m);
    ++cases;
    reached += std::isfinite(expected_m) ? 1 : 0;
    ASSERT_EQ(free_m, expected_m) << "trial " << trial << " k " << k;
    // One point alone, too: a point is never skipped on the way to the first cover.
    for (const Eigen::Vector2d& p : points) {
      ASSERT_EQ(free_arc_length_m({p}, k, footprint, horizon_m, step_m),
                free_arc_length_every_step_m({p}, k, footprint, horizon_m, step_m))
          << "trial " << trial << " k " << k << " point " << p.transpose();
    }
  }
  // Both kinds of answer were exercised.
  EXPECT_GT(reached, cases / 4);
  EXPECT_LT(reached, cases);
}

}  // namespace
}  // namespace formation
