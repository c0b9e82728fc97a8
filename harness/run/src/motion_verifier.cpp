#include "harness/run/motion_verifier.h"

#include <algorithm>
#include <limits>

namespace harness {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from a footprint to a person's cylinder [m], 0 when they touch.
double person_distance_m(const OrientedBox& box, const Eigen::Vector2d& centre, double radius_m) {
  const Eigen::Vector2d local = box.T_world_box.inverse_transform_point(centre);
  const Eigen::Vector2d half(0.5 * box.length_m, 0.5 * box.width_m);
  const Eigen::Vector2d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
  return std::max(0.0, outside.norm() - radius_m);
}

}  // namespace

MotionVerifier::MotionVerifier(const formation::OccupancyMap& map, const std::vector<OrientedBox>& start,
                               std::vector<std::string> robot_names, Checking checking)
    : collision_(map, 1.0), names_(std::move(robot_names)), exhaustive_(checking == Checking::kExhaustive) {
  const std::size_t n = start.size();
  walls_.resize(n);
  pairs_.resize(n * n);
  last_clearance_m_.assign(n, kInfinity);
  for (std::size_t a = 0; a < n; ++a) {
    walls_[a].measured_m = collision_.clearance_m(start[a]);
    for (std::size_t b = a + 1; b < n; ++b) pairs_[a * n + b].measured_m = CollisionWorld::distance_between(start[a], start[b]);
  }
}

void MotionVerifier::record_contact(const std::string& description, const Eigen::Vector2d& where_world_m, double time_s,
                                    RunResult* result) const {
  if (!result->collision_free) return;
  result->collision_free = false;
  result->collision_description = description;
  result->collision_where_m = where_world_m;
  result->collision_time_s = time_s;
}

void MotionVerifier::check_step(const std::vector<OrientedBox>& before, const std::vector<OrientedBox>& after,
                                double time_s, const std::vector<WalkingPerson>& people, bool exact_clearances,
                                RunResult* result) {
  const std::size_t n = before.size();
  std::vector<double> reach(n);
  for (std::size_t k = 0; k < n; ++k) {
    reach[k] = sweep_reach_m(before[k], after[k].T_world_box);
    RobotFigures& figures = result->robots[k];
    double nearest_person = kInfinity;
    for (const WalkingPerson& person : people) {
      nearest_person = std::min(nearest_person, person_distance_m(after[k], person.position_at(time_s), person.radius_m));
    }
    Bound& walls = walls_[k];
    const double lower_before = walls.lower_m();
    walls.moved_since_m += reach[k];
    // The walls' clearance is measured when the bound cannot rule out a contact or a new
    // minimum, or when the recording wants it.
    const bool measure =
        exhaustive_ || exact_clearances || walls.lower_m() <= 0.0 || walls.lower_m() <= figures.min_clearance_m;
    if (measure) {
      // The clearance is below the one measured last plus the motion since (with a
      // millimetre for FCL's tolerance), which spares FCL the walls farther than that.
      walls = Bound{collision_.clearance_m(after[k], walls.measured_m + walls.moved_since_m + 1e-3), 0.0};
      ++exact_queries_;
    } else {
      ++skipped_queries_;
    }
    const double walls_now = measure ? walls.measured_m : kInfinity;  // when skipped: above the minimum
    const double nearest = std::min(walls_now, nearest_person);
    if (measure) last_clearance_m_[k] = nearest;
    figures.min_clearance_m = std::min(figures.min_clearance_m, nearest);
    if (nearest < result->min_clearance_m) {
      result->min_clearance_m = nearest;
      result->min_clearance_where_m = after[k].T_world_box.translation_m;
      result->min_clearance_time_s = time_s;
      result->min_clearance_robot = names_[k];
    }
    // The continuous check, only where the clearance before the step does not already
    // prove the motion clear of the walls.
    bool hit = nearest <= 0.0;
    if (!hit && (exhaustive_ || lower_before <= reach[k]) && collision_.sweep(before[k], after[k].T_world_box).collides) {
      // It touched within the step and is clear again at its end (a corner grazing a
      // wall's corner): the clearance over the step was 0.
      hit = true;
      figures.min_clearance_m = 0.0;
      if (result->min_clearance_m > 0.0) {
        result->min_clearance_m = 0.0;
        result->min_clearance_where_m = after[k].T_world_box.translation_m;
        result->min_clearance_time_s = time_s;
        result->min_clearance_robot = names_[k];
      }
    }
    if (hit) {
      const char* what = nearest_person <= 0.0 ? "a person" : "a wall";
      record_contact("robot '" + names_[k] + "' touched " + what + " at t = " + std::to_string(time_s) + " s",
                     after[k].T_world_box.translation_m, time_s, result);
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      Bound& pair = pairs_[a * n + b];
      const double lower_before = pair.lower_m();
      const double pair_reach = reach[a] + reach[b];
      pair.moved_since_m += pair_reach;
      bool hit = false;
      if (exhaustive_ || pair.lower_m() <= 0.0 || pair.lower_m() <= result->min_inter_robot_distance_m) {
        pair = Bound{CollisionWorld::distance_between(after[a], after[b]), 0.0};
        ++exact_queries_;
        result->min_inter_robot_distance_m = std::min(result->min_inter_robot_distance_m, pair.measured_m);
        hit = pair.measured_m <= 0.0;
      } else {
        ++skipped_queries_;
      }
      if (!hit && (exhaustive_ || lower_before <= pair_reach) &&
          CollisionWorld::sweep_pair(before[a], after[a].T_world_box, before[b], after[b].T_world_box).collides) {
        hit = true;
        result->min_inter_robot_distance_m = 0.0;  // they touched within the step
      }
      if (hit) {
        record_contact("robots '" + names_[a] + "' and '" + names_[b] + "' touched at t = " + std::to_string(time_s) + " s",
                       0.5 * (after[a].T_world_box.translation_m + after[b].T_world_box.translation_m), time_s, result);
      }
    }
  }
}

}  // namespace harness
