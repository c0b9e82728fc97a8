#include "formation/planning/nearness_diagram.h"

#include <algorithm>
#include <limits>
#include <cmath>

#include "formation/common/angle.h"

namespace formation {
namespace {

// A boundary between sector `before` and the next one counter-clockwise, rising towards
// the next (`rises_ccw`) or towards `before`.
struct Boundary {
  int before;
  bool rises_ccw;
};

struct Candidate {
  int distance_sectors;  // from the goal's sector to the candidate's direction
  bool towards_goal;
  int region_first;
  int region_last;
  int gap_obstacle_sector;  // -1 for the goal candidate
  bool region_ccw_of_gap;   // the region lies counter-clockwise of the gap's obstacle
  Eigen::Vector2d intermediate_goal;
};

}  // namespace

const char* to_string(NdSituation situation) {
  switch (situation) {
    case NdSituation::kHighSafetyGoalInRegion: return "HSGR";
    case NdSituation::kHighSafetyWideRegion: return "HSWR";
    case NdSituation::kHighSafetyNarrowRegion: return "HSNR";
    case NdSituation::kLowSafetyOneSide: return "LS1";
    case NdSituation::kLowSafetyTwoSides: return "LS2";
    case NdSituation::kNoWay: return "none";
  }
  return "unknown";
}

NearnessDiagram::NearnessDiagram(const NearnessDiagramOptions& options)
    : options_(options),
      extent_(options.sector_count),
      nearest_m_(options.sector_count, -1.0),
      nearest_point_(options.sector_count, Eigen::Vector2d::Zero()) {
  for (int s = 0; s < options.sector_count; ++s) {
    const double a = sector_angle_rad(s);
    const double c = std::cos(a), sn = std::sin(a);
    double t = std::numeric_limits<double>::infinity();
    const double half_length_m = 0.5 * options.footprint.length_m, half_width_m = 0.5 * options.footprint.width_m;
    if (c > 1e-12) t = std::min(t, half_length_m / c);
    if (c < -1e-12) t = std::min(t, half_length_m / -c);
    if (std::abs(sn) > 1e-12) t = std::min(t, half_width_m / std::abs(sn));
    extent_[s] = t;
  }
}

double NearnessDiagram::sector_angle_rad(int sector) const {
  return -M_PI + (sector + 0.5) * (2.0 * M_PI / options_.sector_count);
}

int NearnessDiagram::sector_of(double angle_rad) const {
  const int n = options_.sector_count;
  const int s = static_cast<int>(std::floor((wrap_angle(angle_rad) + M_PI) / (2.0 * M_PI) * n));
  return ((s % n) + n) % n;
}

// Can the robot reach `goal` (robot frame) along the straight way to it? Not when the goal
// lies within half a passage width of an obstacle, or when obstacles on the left and on
// the right of the way, before the goal, leave less than a passage width between them.
bool NearnessDiagram::reachable(const Eigen::Vector2d& goal) const {
  const double distance = goal.norm();
  if (distance < 1e-9) return true;
  const Eigen::Vector2d along = goal / distance;
  const Eigen::Vector2d left(-along.y(), along.x());
  const double width = options_.discontinuity_m;
  thread_local std::vector<Eigen::Vector2d> on_left, on_right;
  on_left.clear();
  on_right.clear();
  for (const Eigen::Vector2d& p : points_) {
    const double x = p.dot(along), y = p.dot(left);
    if (x < 0.0 || x >= distance || std::abs(y) > width) continue;
    if ((p - goal).squaredNorm() < 0.25 * width * width) return false;
    (y > 0.0 ? on_left : on_right).push_back(p);
  }
  for (const Eigen::Vector2d& l : on_left) {
    for (const Eigen::Vector2d& r : on_right) {
      if ((l - r).squaredNorm() < width * width) return false;
    }
  }
  return true;
}

NdMotion NearnessDiagram::step(const std::vector<Eigen::Vector2d>& obstacles_robot_m,
                               const Eigen::Vector2d& goal_robot_m) {
  const int n = options_.sector_count;
  const auto next = [n](int s) { return (s + 1) % n; };
  const auto ccw_distance = [n](int from, int to) { return ((to - from) % n + n) % n; };

  std::fill(nearest_m_.begin(), nearest_m_.end(), -1.0);
  points_.clear();
  for (const Eigen::Vector2d& p : obstacles_robot_m) {
    const double r = p.norm();
    if (!std::isfinite(r) || r > options_.max_range_m) continue;
    points_.push_back(p);
    const int s = sector_of(std::atan2(p.y(), p.x()));
    if (nearest_m_[s] < 0.0 || r < nearest_m_[s]) {
      nearest_m_[s] = r;
      nearest_point_[s] = p;
    }
  }
  // A point inside the footprint is treated as touching it.
  for (int s = 0; s < n; ++s) {
    if (nearest_m_[s] >= 0.0) nearest_m_[s] = std::max(nearest_m_[s], extent_[s] + 0.01);
  }

  NdMotion motion;
  const double goal_angle = std::atan2(goal_robot_m.y(), goal_robot_m.x());
  const int goal_sector = sector_of(goal_angle);
  const bool goal_in_view = nearest_m_[goal_sector] < 0.0 || goal_robot_m.norm() <= nearest_m_[goal_sector];

  // Gaps between neighbouring sectors.
  std::vector<Boundary> boundaries;
  for (int s = 0; s < n; ++s) {
    const double a = nearest_m_[s], b = nearest_m_[next(s)];
    const bool a_free = a < 0.0, b_free = b < 0.0;
    if (a_free && b_free) continue;
    if (a_free != b_free) {
      boundaries.push_back({s, b_free});
    } else if (std::abs(a - b) >= options_.discontinuity_m) {
      boundaries.push_back({s, b > a});
    }
  }

  // Candidate directions: the goal, and each gap that rises into a region.
  std::vector<Candidate> candidates;
  const double far_m = options_.max_range_m + options_.discontinuity_m;
  if (boundaries.empty()) {
    if (goal_in_view) candidates.push_back({0, true, 0, n - 1, -1, true, goal_robot_m});
  } else {
    const std::size_t count = boundaries.size();
    for (std::size_t k = 0; k < count; ++k) {
      const Boundary& start = boundaries[k];
      const Boundary& end = boundaries[(k + 1) % count];
      const int first = next(start.before), last = end.before;  // region: first..last ccw
      const bool contains_goal = ccw_distance(first, goal_sector) <= ccw_distance(first, last);
      if (contains_goal && goal_in_view) candidates.push_back({0, true, first, last, -1, true, goal_robot_m});
      // Where a gap leads: when its free side is empty, beyond everything seen along the
      // line that passes the obstacle's edge half a passage width on the free side (a line
      // through the edge itself would have the edge's own points on both its sides);
      // between the two edges otherwise.
      const auto gap_goal = [&](int obstacle_sector, int free_sector, bool free_side_ccw) -> Eigen::Vector2d {
        if (nearest_m_[free_sector] < 0.0) {
          const Eigen::Vector2d& edge = nearest_point_[obstacle_sector];
          const double offset = std::atan2(0.5 * options_.discontinuity_m, edge.norm());
          const double angle = std::atan2(edge.y(), edge.x()) + (free_side_ccw ? offset : -offset);
          return far_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        }
        return 0.5 * (nearest_point_[obstacle_sector] + nearest_point_[free_sector]);
      };
      if (start.rises_ccw) {  // obstacle at start.before, free side at `first`
        candidates.push_back({std::min(ccw_distance(first, goal_sector), ccw_distance(goal_sector, first)), false, first,
                              last, start.before, true, gap_goal(start.before, first, true)});
      }
      if (!end.rises_ccw) {  // obstacle at next(last), free side at `last`
        candidates.push_back({std::min(ccw_distance(last, goal_sector), ccw_distance(goal_sector, last)), false, first,
                              last, next(last), false, gap_goal(next(last), last, false)});
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.distance_sectors != b.distance_sectors) return a.distance_sectors < b.distance_sectors;
    return a.towards_goal && !b.towards_goal;
  });
  const Candidate* chosen = nullptr;
  for (const Candidate& candidate : candidates) {
    if (reachable(candidate.intermediate_goal)) {
      chosen = &candidate;
      break;
    }
  }
  if (chosen == nullptr) return motion;  // kNoWay, speed 0
  motion.region_first_sector = chosen->region_first;
  motion.region_last_sector = chosen->region_last;

  // The direction the region offers, before the obstacles inside the security distance.
  const int region_width = ccw_distance(chosen->region_first, chosen->region_last) + 1;
  const bool wide = region_width > n / 4;
  double direction;
  NdSituation high_safety;
  if (chosen->towards_goal) {
    direction = goal_angle;
    high_safety = NdSituation::kHighSafetyGoalInRegion;
  } else if (wide) {
    const Eigen::Vector2d& p = nearest_point_[chosen->gap_obstacle_sector];
    const double clearance = std::atan2(0.5 * options_.discontinuity_m + options_.security_distance_m, p.norm());
    direction = std::atan2(p.y(), p.x()) + (chosen->region_ccw_of_gap ? clearance : -clearance);
    high_safety = NdSituation::kHighSafetyWideRegion;
  } else {
    direction = sector_angle_rad((chosen->region_first + region_width / 2) % n);
    high_safety = NdSituation::kHighSafetyNarrowRegion;
  }
  direction = wrap_angle(direction);

  // The nearest obstacle inside the security distance on each side of that direction,
  // by distance from the footprint over the security distance.
  int left = -1, right = -1;
  double left_ratio = 1.0, right_ratio = 1.0;
  for (int s = 0; s < n; ++s) {
    if (nearest_m_[s] < 0.0) continue;
    const double ratio = (nearest_m_[s] - extent_[s]) / options_.security_distance_m;
    if (ratio > 1.0) continue;
    const double angle = std::atan2(nearest_point_[s].y(), nearest_point_[s].x());
    if (wrap_angle(angle - direction) >= 0.0) {
      if (left < 0 || ratio < left_ratio) left = s, left_ratio = ratio;
    } else {
      if (right < 0 || ratio < right_ratio) right = s, right_ratio = ratio;
    }
  }

  double safety = 1.0;
  if (left < 0 && right < 0) {
    motion.situation = high_safety;
  } else if (left >= 0 && right >= 0) {
    // LS2: steer between the two, away from the nearer one in proportion.
    motion.situation = NdSituation::kLowSafetyTwoSides;
    const double sum = left_ratio + right_ratio;
    const double balance = sum > 1e-9 ? (left_ratio - right_ratio) / sum : 0.0;
    direction += balance * (balance < 0.0 ? direction + M_PI / 2.0 : M_PI / 2.0 - direction);
    safety = std::min(left_ratio, right_ratio);
  } else {
    // LS1: blend the region's direction with the direction away from the obstacle, the
    // more the nearer it is.
    motion.situation = NdSituation::kLowSafetyOneSide;
    const int s = left >= 0 ? left : right;
    const double ratio = left >= 0 ? left_ratio : right_ratio;
    const double away = std::atan2(nearest_point_[s].y(), nearest_point_[s].x()) + M_PI;
    const double away_near_direction = wrap_angle(away - direction) + direction;
    direction = direction * ratio + away_near_direction * (1.0 - ratio);
    safety = ratio;
  }
  motion.direction_rad = wrap_angle(std::clamp(direction, -M_PI + 0.01, M_PI - 0.01));
  const double heading_factor = std::max(0.0, 1.0 - std::abs(motion.direction_rad) / (M_PI / 2.0));
  motion.speed_fraction = std::clamp(safety, 0.0, 1.0) * heading_factor;
  // Emergency stop, as Player's nd has one: never drive the footprint straight into an
  // obstacle inside the security distance; turn in place instead.
  const Eigen::Vector2d along(std::cos(motion.direction_rad), std::sin(motion.direction_rad));
  const Eigen::Vector2d across(-along.y(), along.x());
  const double reach = extent_[sector_of(motion.direction_rad)] + options_.security_distance_m;
  for (const Eigen::Vector2d& p : points_) {
    const double x = p.dot(along);
    if (x > 0.0 && x < reach && std::abs(p.dot(across)) < 0.5 * options_.footprint.width_m) {
      motion.speed_fraction = 0.0;
      motion.emergency_stop = true;
      break;
    }
  }
  return motion;
}

}  // namespace formation
