#include "formation/control/free_arc.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {
namespace {

// Below this |curvature| [1/m] the arc is taken as straight (a radius of 1 km).
constexpr double kStraightCurvature_per_m = 1e-3;

// The footprint's pose after arc length s_m along the arc of curvature k (robot frame at
// the arc's start): its heading's cosine and sine, and its centre.
struct ArcPose {
  ArcPose(double k, double s_m) : c(std::cos(k * s_m)), s(std::sin(k * s_m)), origin_m(s / k, (1.0 - c) / k) {}
  // True when `p` lies under the footprint placed at this pose.
  bool covers(const Eigen::Vector2d& p, const Footprint& footprint) const {
    const Eigen::Vector2d d = p - origin_m;
    return footprint.covers({c * d.x() + s * d.y(), -s * d.x() + c * d.y()});
  }
  double c, s;
  Eigen::Vector2d origin_m;
};

// Slack on the footprint's circumradius for the step windows [m]: far above the rounding
// of the cover test, so no step the test would pass lies outside a window.
constexpr double kCoverSlack_m = 1e-6;

// The runs of arc steps, in order, at which the footprint's centre comes within reach_m of
// a point at `p_from_centre_m` (from the turn's centre, rho = its norm). The centre's
// bearing from the turn's centre is start_bearing_rad + sign * step_rad * i at step i;
// `steps` is the last step. Each run is widened by a step either side.
struct StepWindows {
  int first[3], last[3];
  int count = 0;
};
StepWindows step_windows(const Eigen::Vector2d& p_from_centre_m, double rho_m, double radius_m, double reach_m,
                         double sign, double start_bearing_rad, double step_rad, double horizon_rad, int steps) {
  StepWindows out;
  const double cosine = (radius_m * radius_m + rho_m * rho_m - reach_m * reach_m) / (2.0 * radius_m * rho_m);
  if (!(cosine > -1.0) || !(step_rad > 0.0) || horizon_rad > 2.0 * M_PI) {
    // Within reach at every bearing, or an arc that turns more than once: every step.
    out.first[0] = 0;
    out.last[0] = steps;
    out.count = 1;
    return out;
  }
  if (cosine > 1.0) return out;  // never within reach
  const double half_rad = std::acos(cosine);
  // How far the centre's bearing turns before it points at p, in [0, 2 pi).
  double ahead_rad = std::fmod(sign * (std::atan2(p_from_centre_m.y(), p_from_centre_m.x()) - start_bearing_rad), 2.0 * M_PI);
  if (ahead_rad < 0.0) ahead_rad += 2.0 * M_PI;
  // Within one turn the runs lie round ahead - 2 pi (its end past 0), ahead and ahead + 2 pi.
  for (int turn = -1; turn <= 1 && out.count < 3; ++turn) {
    const double low_rad = ahead_rad + 2.0 * M_PI * turn - half_rad, high_rad = ahead_rad + 2.0 * M_PI * turn + half_rad;
    if (high_rad < 0.0 || low_rad > horizon_rad) continue;
    const int first = std::max(0, static_cast<int>(std::floor(low_rad / step_rad)) - 1);
    const int last = std::min(steps, static_cast<int>(std::ceil(high_rad / step_rad)) + 1);
    if (first > last) continue;
    if (out.count > 0 && first <= out.last[out.count - 1] + 1) {
      out.last[out.count - 1] = std::max(out.last[out.count - 1], last);  // overlapping runs join
      continue;
    }
    out.first[out.count] = first;
    out.last[out.count] = last;
    ++out.count;
  }
  return out;
}

// The poses at steps 0, 1, 2, ... of one arc, computed as far as the points ask for them:
// one sine and cosine per step and arc, not per step and point. Reused by the thread.
template <typename Pose, typename MakePose>
const Pose& pose_at_step(std::vector<Pose>* poses, int i, const MakePose& make) {
  while (static_cast<int>(poses->size()) <= i) poses->push_back(make(static_cast<int>(poses->size())));
  return (*poses)[static_cast<std::size_t>(i)];
}

}  // namespace

Pose2 pose_along_arc(double curvature_per_m, double arc_length_m) {
  if (curvature_per_m == 0.0) return Pose2{{arc_length_m, 0.0}, 0.0};
  const ArcPose pose(curvature_per_m, arc_length_m);
  return Pose2{pose.origin_m, curvature_per_m * arc_length_m};
}

double free_arc_length_m(const std::vector<Eigen::Vector2d>& points_robot_m, double curvature_per_m,
                         const Footprint& footprint, double horizon_m, double step_m) {
  const double half_length_m = 0.5 * footprint.length_m, half_width_m = 0.5 * footprint.width_m;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (std::abs(curvature_per_m) < kStraightCurvature_per_m) {
    double free_m = kInfinity;
    for (const Eigen::Vector2d& p : points_robot_m) {
      if (p.x() > 0.0 && std::abs(p.y()) <= half_width_m) free_m = std::min(free_m, std::max(0.0, p.x() - half_length_m));
    }
    return free_m <= horizon_m ? free_m : kInfinity;
  }
  // On an arc every point of the footprint turns about the centre of rotation (0, 1/k): a
  // point nearer to it than the footprint's nearest point, or farther than its farthest
  // corner, is never covered, and needs no steps.
  const Eigen::Vector2d centre(0.0, 1.0 / curvature_per_m);
  const double far_m = std::hypot(half_length_m, std::abs(centre.y()) + half_width_m);
  const double near_m = std::max(0.0, std::abs(centre.y()) - half_width_m);
  // Each point is tested only at the steps where the footprint's centre can be within the
  // footprint's circumradius of it: on the circle of radius R round the turn's centre, the
  // centre's bearing from there must lie within acos((R^2 + rho^2 - r^2) / (2 R rho)) of
  // the point's (rho: the point's distance from the turn's centre). The steps are tested
  // in order and the first cover wins, as if every step were tested.
  const int steps = static_cast<int>(std::ceil(horizon_m / step_m));
  thread_local std::vector<ArcPose> poses;
  poses.clear();
  const auto make_pose = [&](int i) { return ArcPose(curvature_per_m, std::min(horizon_m, i * step_m)); };
  const double radius_m = std::abs(centre.y());
  const double reach_m = std::hypot(half_length_m, half_width_m) + kCoverSlack_m;
  const double sign = curvature_per_m > 0.0 ? 1.0 : -1.0;
  const double start_bearing_rad = -sign * M_PI / 2.0;  // of the robot's centre, from the turn's centre
  const double step_rad = std::abs(curvature_per_m) * step_m;
  const double horizon_rad = std::abs(curvature_per_m) * horizon_m;
  double free_m = kInfinity;
  for (const Eigen::Vector2d& p : points_robot_m) {
    const double from_centre_m = (p - centre).norm();
    if (from_centre_m > far_m || from_centre_m < near_m) continue;
    // A point under the footprint behind its centre is one the body drives off.
    if (p.x() <= 0.0 && footprint.covers(p)) continue;
    const StepWindows windows = step_windows(p - centre, from_centre_m, radius_m, reach_m, sign, start_bearing_rad,
                                             step_rad, horizon_rad, steps);
    bool reached = false;
    for (int w = 0; w < windows.count && !reached; ++w) {
      for (int i = windows.first[w]; i <= windows.last[w]; ++i) {
        if ((i - 1) * step_m >= free_m) {  // cannot be reached sooner than one found before
          reached = true;
          break;
        }
        if (pose_at_step(&poses, i, make_pose).covers(p, footprint)) {
          free_m = i == 0 ? 0.0 : std::min(horizon_m, (i - 1) * step_m);
          reached = true;
          break;
        }
      }
    }
  }
  return free_m;
}

double free_turn_angle_rad(const std::vector<Eigen::Vector2d>& points_robot_m, double direction,
                           const Footprint& footprint, double horizon_rad, double step_rad,
                           double beyond_corners_m) {
  const double half_length_m = 0.5 * footprint.length_m, half_width_m = 0.5 * footprint.width_m;
  const double circumradius_m = std::hypot(half_length_m, half_width_m);
  const double sign = direction >= 0.0 ? 1.0 : -1.0;
  const int steps = static_cast<int>(std::ceil(horizon_rad / step_rad));
  // The corners' bearings from the centre (front left, front right, rear left, rear right).
  const double corner_rad = std::atan2(half_width_m, half_length_m);
  const double corner_bearings_rad[4] = {corner_rad, -corner_rad, M_PI - corner_rad, corner_rad - M_PI};
  // The turned footprint's heading, cosine and sine, per step.
  thread_local std::vector<Eigen::Vector2d> turns;
  turns.clear();
  const auto make_turn = [&](int i) {
    const double angle = sign * std::min(horizon_rad, i * step_rad);
    return Eigen::Vector2d(std::cos(angle), std::sin(angle));
  };
  double free_rad = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : points_robot_m) {
    const double range_m = p.norm();
    if (range_m > circumradius_m + beyond_corners_m) continue;  // no turn comes near it
    if (range_m > circumradius_m) {
      // Just beyond the corners' circle: reached when a corner's bearing, turning, reaches
      // the point's. The first step at or past that angle is the contact step.
      const double bearing_rad = std::atan2(p.y(), p.x());
      double reached_rad = std::numeric_limits<double>::infinity();
      for (const double corner_bearing_rad : corner_bearings_rad) {
        double ahead_rad = std::fmod(sign * (bearing_rad - corner_bearing_rad), 2.0 * M_PI);
        if (ahead_rad < 0.0) ahead_rad += 2.0 * M_PI;
        reached_rad = std::min(reached_rad, ahead_rad);
      }
      if (reached_rad > horizon_rad) continue;
      const double contact_step = std::ceil(reached_rad / step_rad - 1e-9);
      free_rad = std::min(free_rad, std::max(0.0, (contact_step - 1.0) * step_rad));
      continue;
    }
    for (int i = 0; i <= steps; ++i) {
      if ((i - 1) * step_rad >= free_rad) break;
      // The point in the frame of the footprint turned by step i's angle.
      const Eigen::Vector2d& turn = pose_at_step(&turns, i, make_turn);
      const double c = turn.x(), sn = turn.y();
      const double x = c * p.x() + sn * p.y(), y = -sn * p.x() + c * p.y();
      if (footprint.covers({x, y})) {
        free_rad = i == 0 ? 0.0 : std::min(horizon_rad, (i - 1) * step_rad);
        break;
      }
    }
  }
  return free_rad;
}

}  // namespace formation
