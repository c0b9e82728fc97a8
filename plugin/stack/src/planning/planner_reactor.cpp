#include "formation/planning/planner_reactor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formation/common/saturation.h"
#include "formation/planning/blockage_diagnosis.h"

namespace formation {

PlannerReactor::PlannerReactor(const OccupancyGrid& prior_map, const PlannerReactorOptions& options,
                               const Footprint& footprint)
    : options_(options),
      global_map_(prior_map, options.global_inflation.profile(footprint), options.prior_wall_tolerance_m,
                  options.global_map_range_m),
      estar_(prior_map.geometry(), options.estar),
      local_map_(options.local_window_cells, options.local_resolution_m, options.local_inflation.profile(footprint)),
      dstar_(local_map_),
      nd_(options.nd) {
  for (const CellIndex& c : global_map_.costed_cells()) estar_.set_cost(c, global_map_.cost(c));
}

void PlannerReactor::set_goal(const Eigen::Vector2d& goal_world_m) {
  goal_world_m_ = goal_world_m;
  goal_error_.reset();
  progress_anchor_s_.reset();
  status_ = PlannerStatus{};
  plan_start_world_m_.reset();
  const GridGeometry& g = global_map_.geometry();
  const CellIndex cell = g.cell_of(goal_world_m);
  if (!goal_world_m.allFinite() || !g.contains(cell)) {
    goal_error_ = AttractionStatus::kGoalOutsideMap;
    return;
  }
  if (global_map_.blocked(cell)) {
    goal_error_ = AttractionStatus::kGoalInObstacle;
    return;
  }
  estar_.set_goal(goal_world_m);
  window_placed_ = false;  // the local goal is chosen once the window is placed
}

std::optional<PlanBlockage> PlannerReactor::diagnose_blockage(const Eigen::Vector2d& leader_world_m) const {
  const GridGeometry& g = global_map_.geometry();
  if (!goal_world_m_ || !g.contains(g.cell_of(*goal_world_m_)) || !g.contains(g.cell_of(leader_world_m))) {
    return std::nullopt;
  }
  return find_plan_blockage(g, global_map_.obstacle_mask(), leader_world_m, *goal_world_m_,
                            global_map_.lethal_radius_m());
}

void PlannerReactor::clear_goal() {
  goal_world_m_.reset();
  goal_error_.reset();
  status_ = PlannerStatus{};
  plan_start_world_m_.reset();
}

std::vector<Eigen::Vector2d> PlannerReactor::plan_path_world_m() const {
  if (!plan_start_world_m_) return {};
  return estar_.extract_path(*plan_start_world_m_);
}

// A replan: a cell that became blocked lies on the plan being followed, or next to it. The
// plan is the one E* gave before hearing of the change.
bool PlannerReactor::change_blocks_plan() const {
  if (!status_.plan_valid) return false;
  const auto blocked = [&](const CellIndex& c) { return global_map_.blocked(c); };
  if (std::none_of(changed_.begin(), changed_.end(), blocked)) return false;
  const GridGeometry& g = global_map_.geometry();
  const std::vector<Eigen::Vector2d> path = plan_path_world_m();
  for (const CellIndex& c : changed_) {
    if (!blocked(c)) continue;
    for (const Eigen::Vector2d& q : path) {
      const CellIndex on_path = g.cell_of(q);
      if (std::abs(on_path.x - c.x) <= 1 && std::abs(on_path.y - c.y) <= 1) return true;
    }
  }
  return false;
}

Attraction PlannerReactor::stop(AttractionStatus status) {
  status_.status = status;
  Attraction attraction;
  attraction.status = status;
  return attraction;
}

// Where the local goal may lie: the window shrunk by the margin, world [m].
Eigen::AlignedBox2d PlannerReactor::local_goal_region() const {
  const RollingWindow& window = local_map_.window();
  const double r = window.resolution_m();
  const Eigen::Vector2d low = r * Eigen::Vector2d(window.min_cell().x, window.min_cell().y) +
                              Eigen::Vector2d::Constant(options_.local_goal_margin_m);
  const Eigen::Vector2d high = low + Eigen::Vector2d::Constant(window.size() * r - 2.0 * options_.local_goal_margin_m);
  return Eigen::AlignedBox2d(low, high);
}

// The local goal: the last point of the global path inside the goal region, moved back
// along the path to a cell the local map leaves free.
void PlannerReactor::update_local_goal(const Eigen::Vector2d& leader_world_m) {
  const RollingWindow& window = local_map_.window();
  const Eigen::AlignedBox2d region = local_goal_region();
  const std::vector<Eigen::Vector2d>& path = status_.global_path_ahead;
  std::size_t last = 0;
  while (last + 1 < path.size() && region.contains(path[last + 1])) ++last;
  std::optional<Eigen::Vector2d> candidate;
  for (std::size_t k = last + 1; k-- > 0;) {
    if (!local_map_.blocked(window.cell_of(path[k])) || k == 0) {
      candidate = path[k];
      break;
    }
  }
  if (!candidate) return;
  const bool keep = status_.local_goal && dstar_.goal() && window.contains(*dstar_.goal()) &&
                    (*candidate - *status_.local_goal).norm() <= options_.local_goal_shift_m &&
                    (*status_.local_goal - leader_world_m).norm() > options_.lookahead_m;
  if (keep) return;
  status_.local_goal = candidate;
  dstar_.set_goal(window.cell_of(*candidate));
}

Attraction PlannerReactor::compute(const RobotState& leader, const LaserScan* scan_given, double now_s) {
  if (!goal_world_m_) return stop(AttractionStatus::kNoGoal);
  if (goal_error_) return stop(*goal_error_);
  const Pose2& T_world_leader = leader.T_world_robot;
  const Eigen::Vector2d p = T_world_leader.translation_m;

  if ((p - *goal_world_m_).norm() <= options_.goal_tolerance_m) {
    progress_anchor_s_.reset();
    plan_start_world_m_.reset();
    status_.global_path_ahead.clear();
    status_.local_path.clear();
    return stop(AttractionStatus::kGoalReached);
  }

  // The scan: without a valid reading there is nothing to avoid obstacles with.
  if (scan_given == nullptr) return stop(AttractionStatus::kNoScan);
  const LaserScan* scan = &held_scan_.place(*scan_given, T_world_leader, leader.stamp_s, leader.velocity());
  const bool scan_is_new = !held_scan_.last_was_held();
  extract_scan_points(*scan, options_.nd.max_range_m, &scan_points_);
  bool any_reading = false;
  for (std::size_t k = 0; k < scan->ranges_m.size() && !any_reading; ++k) {
    any_reading = scan->reading_kind(k) != ReadingKind::kInvalid;
  }
  if (!any_reading) return stop(AttractionStatus::kNoScan);

  // Global level: what a new scan shows goes into the map; E* repairs only what changed.
  changed_.clear();
  if (scan_is_new) global_map_.integrate(*scan, T_world_leader, &changed_);
  if (change_blocks_plan()) ++status_.replans;
  for (const CellIndex& c : changed_) estar_.set_cost(c, global_map_.cost(c));
  // Until this cycle plans, there is no plan to show: E* may have changed under the last.
  plan_start_world_m_.reset();
  status_.global_path_ahead.clear();
  const GridGeometry& g = global_map_.geometry();
  if (!g.contains(g.cell_of(p))) {
    status_.plan_valid = false;
    return stop(AttractionStatus::kGoalUnreachable);
  }
  if (global_map_.blocked(g.cell_of(*goal_world_m_))) {
    status_.plan_valid = false;
    return stop(AttractionStatus::kGoalInObstacle);
  }
  // A leader inside an obstacle's inflated margin plans from the best free cell beside it.
  Eigen::Vector2d plan_start = p;
  const CellIndex leader_cell = g.cell_of(p);
  if (global_map_.blocked(leader_cell)) {
    estar_.repair_all();
    double best = std::numeric_limits<double>::infinity();
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const CellIndex c{leader_cell.x + dx, leader_cell.y + dy};
        if (g.contains(c) && estar_.value(c) < best) {
          best = estar_.value(c);
          plan_start = g.centre_of(c);
        }
      }
    }
  }
  status_.estar_cells_expanded = estar_.repair_until(plan_start);
  status_.plan_valid = estar_.reaches_goal(plan_start);
  if (!status_.plan_valid) return stop(AttractionStatus::kGoalUnreachable);
  plan_start_world_m_ = plan_start;

  // Stuck: no progress of stuck_distance_m within stuck_time_s.
  if (!progress_anchor_s_ || (p - progress_anchor_m_).norm() >= options_.stuck_distance_m) {
    progress_anchor_m_ = p;
    progress_anchor_s_ = now_s;
  } else if (now_s - *progress_anchor_s_ > options_.stuck_time_s) {
    return stop(AttractionStatus::kStuck);
  }

  // Local level: the window follows the leader; D* Lite repairs after the scan.
  const RollingWindow& window = local_map_.window();
  const Eigen::Vector2d window_centre =
      window.resolution_m() * (Eigen::Vector2d(window.min_cell().x, window.min_cell().y) +
                               Eigen::Vector2d::Constant(0.5 * window.size()));
  changed_.clear();
  entered_.clear();
  if (!window_placed_ || (p - window_centre).norm() > options_.recentre_distance_m) {
    local_map_.move_to(window.min_cell_centred_on(p), &changed_, &entered_);
    if (!window_placed_) status_.local_goal.reset();
    window_placed_ = true;
    dstar_.window_moved(entered_);
  }
  if (scan_is_new) local_map_.integrate(*scan, T_world_leader, &changed_);
  dstar_.cells_changed(changed_);
  // The local goal and ND look at the global path only this far (local_goal_region, the
  // lookahead): E* descends no further.
  status_.global_path_ahead =
      estar_.extract_path(plan_start, DescentHorizon{local_goal_region(), p, options_.lookahead_m});
  update_local_goal(p);
  status_.local_path.clear();
  if (status_.local_goal) {
    const double cost = dstar_.plan(window.cell_of(p), &status_.dstar_cells_expanded);
    if (std::isfinite(cost)) status_.local_path = dstar_.path();
  }

  // The reactive step aims at the point of the local path one lookahead ahead (the
  // global path when the local level found none: the leader may be inside an inflated
  // zone, where ND still keeps it off the obstacles).
  const std::vector<Eigen::Vector2d>& path =
      status_.local_path.empty() ? status_.global_path_ahead : status_.local_path;
  Eigen::Vector2d target = path.back();
  for (const Eigen::Vector2d& q : path) {
    if ((q - p).norm() >= options_.lookahead_m) {
      target = q;
      break;
    }
  }
  status_.nd_target = target;
  status_.nd = nd_.step(scan_points_.points_robot_m, T_world_leader.inverse_transform_point(target));
  if (status_.nd.situation == NdSituation::kNoWay) {
    status_.status = AttractionStatus::kDriving;
    Attraction waiting;  // nowhere to go this cycle: no force, keep planning
    waiting.status = AttractionStatus::kDriving;
    return waiting;
  }

  const double theta = status_.nd.direction_rad;
  const double lateral = std::abs(theta) <= M_PI / 2.0 ? std::sin(theta) : (theta > 0.0 ? 1.0 : -1.0);
  const double approach = std::clamp((p - *goal_world_m_).norm() / options_.slow_down_distance_m,
                                     options_.slow_down_min_fraction, 1.0);
  const Eigen::Vector2d force_robot(options_.max_force_N * status_.nd.speed_fraction * approach,
                                    options_.max_force_N * options_.turn_gain * lateral);
  const SaturatedVector bounded = saturate_norm(force_robot, options_.max_force_N);
  Attraction attraction;
  attraction.force_world_N = T_world_leader.rotate_to_parent(bounded.value);
  attraction.saturated = bounded.saturated;
  attraction.status = AttractionStatus::kDriving;
  status_.status = AttractionStatus::kDriving;
  return attraction;
}

}  // namespace formation
