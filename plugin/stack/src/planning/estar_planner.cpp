#include "formation/planning/estar_planner.h"

#include <algorithm>
#include <cmath>

namespace formation {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kAxisNeighbours[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};

}  // namespace

EStarPlanner::EStarPlanner(const GridGeometry& geometry, const EStarOptions& options)
    : geometry_(geometry),
      options_(options),
      cost_(geometry.cell_count(), 1.0),
      seed_(geometry.cell_count(), 0),
      value_(geometry.cell_count(), kInfinity),
      rhs_(geometry.cell_count(), kInfinity),
      queue_(geometry.cell_count()) {}

void EStarPlanner::set_goal(const Eigen::Vector2d& goal_world_m) {
  goal_world_m_ = goal_world_m;
  reset_values();
}

void EStarPlanner::reset_values() {
  std::fill(value_.begin(), value_.end(), kInfinity);
  std::fill(rhs_.begin(), rhs_.end(), kInfinity);
  std::fill(seed_.begin(), seed_.end(), 0);
  queue_.clear();
  if (!goal_world_m_) return;
  const double h = geometry_.resolution_m;
  const CellIndex goal_cell = geometry_.cell_of(*goal_world_m_);
  const int reach = static_cast<int>(std::ceil(options_.exact_seed_radius_cells)) + 1;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const CellIndex c{goal_cell.x + dx, goal_cell.y + dy};
      if (!geometry_.contains(c) || blocked(c)) continue;
      const double distance_m = (geometry_.centre_of(c) - *goal_world_m_).norm();
      // The goal's own cell is always a seed, so a goal off the cell centre still works.
      const bool in_disk = distance_m <= options_.exact_seed_radius_cells * h || c == goal_cell;
      if (!in_disk || !line_of_sight_to_goal(c)) continue;
      const std::size_t i = geometry_.linear(c);
      seed_[i] = 1;
      rhs_[i] = distance_m;
      push(i);
    }
  }
}

// Samples the segment from the cell centre to the goal at quarter-cell steps; blocked if
// any sample falls in a blocked cell.
bool EStarPlanner::line_of_sight_to_goal(const CellIndex& cell) const {
  const Eigen::Vector2d from = geometry_.centre_of(cell);
  const Eigen::Vector2d to = *goal_world_m_;
  const double length = (to - from).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(4.0 * length / geometry_.resolution_m)));
  for (int k = 0; k <= steps; ++k) {
    const CellIndex c = geometry_.cell_of(from + (to - from) * (static_cast<double>(k) / steps));
    if (!geometry_.contains(c) || blocked(c)) return false;
  }
  return true;
}

void EStarPlanner::set_blocked(const CellIndex& cell, bool is_blocked) { set_cost(cell, is_blocked ? kBlocked : 1.0); }

void EStarPlanner::set_cost(const CellIndex& cell, double cost_per_m) {
  const std::size_t i = geometry_.linear(cell);
  if (cost_[i] == cost_per_m) return;
  const bool flips = (cost_[i] == kBlocked) != (cost_per_m == kBlocked);
  cost_[i] = cost_per_m;
  if (!goal_world_m_) return;
  const CellIndex goal_cell = geometry_.cell_of(*goal_world_m_);
  const int reach = static_cast<int>(std::ceil(options_.exact_seed_radius_cells)) + 1;
  if (flips && std::abs(cell.x - goal_cell.x) <= reach && std::abs(cell.y - goal_cell.y) <= reach) {
    reset_values();
    return;
  }
  update_cell(i);
  for (const auto& d : kAxisNeighbours) {
    const CellIndex n{cell.x + d[0], cell.y + d[1]};
    if (geometry_.contains(n)) update_cell(geometry_.linear(n));
  }
}

double EStarPlanner::lookahead(std::size_t index) const {
  if (cost_[index] == kBlocked) return kInfinity;
  if (is_seed(index)) return rhs_[index];
  const std::size_t width = static_cast<std::size_t>(geometry_.width);
  const std::size_t x = index % width, y = index / width;
  const double left = x > 0 ? value_[index - 1] : kInfinity;
  const double right = x + 1 < width ? value_[index + 1] : kInfinity;
  const double down = y > 0 ? value_[index - width] : kInfinity;
  const double up = y + 1 < static_cast<std::size_t>(geometry_.height) ? value_[index + width] : kInfinity;
  const double a = std::min(left, right);
  const double b = std::min(down, up);
  const double h = cost_[index] * geometry_.resolution_m;
  if (a == kInfinity && b == kInfinity) return kInfinity;
  const double difference = std::abs(a - b);
  if (difference >= h) return std::min(a, b) + h;
  return 0.5 * (a + b + std::sqrt(2.0 * h * h - difference * difference));
}

void EStarPlanner::push(std::size_t index) {
  queue_.set(static_cast<std::uint32_t>(index), std::min(value_[index], rhs_[index]));
}

void EStarPlanner::update_cell(std::size_t index) {
  if (!is_seed(index) || cost_[index] == kBlocked) rhs_[index] = lookahead(index);
  if (value_[index] != rhs_[index]) {
    push(index);
  } else {
    queue_.erase(static_cast<std::uint32_t>(index));
  }
}

template <typename Done>
std::size_t EStarPlanner::propagate(const Done& done) {
  std::size_t expanded = 0;
  while (!queue_.empty() && !done()) {
    const std::size_t index = queue_.top();
    queue_.pop();
    ++expanded;
    const CellIndex c = geometry_.from_linear(index);
    if (value_[index] > rhs_[index]) {
      value_[index] = rhs_[index];  // lowered: final
    } else {
      value_[index] = kInfinity;  // raised: recompute it and what depended on it
      update_cell(index);
    }
    for (const auto& d : kAxisNeighbours) {
      const CellIndex n{c.x + d[0], c.y + d[1]};
      if (geometry_.contains(n)) update_cell(geometry_.linear(n));
    }
  }
  return expanded;
}

std::size_t EStarPlanner::repair_until(const Eigen::Vector2d& robot_world_m) {
  const CellIndex robot = geometry_.cell_of(robot_world_m);
  if (!geometry_.contains(robot)) return 0;
  const std::size_t r = geometry_.linear(robot);
  // LPA*'s stopping rule: the robot's cell is consistent and nothing queued can lower it.
  return propagate([&] { return value_[r] == rhs_[r] && queue_.top_key() >= value_[r]; });
}

std::size_t EStarPlanner::repair_all() {
  return propagate([] { return false; });
}

bool EStarPlanner::fully_consistent() const {
  for (std::size_t i = 0; i < value_.size(); ++i) {
    if (value_[i] != rhs_[i]) return false;
  }
  return true;
}

// Gradient of the navigation function at a point given in cell coordinates: upwind
// differences at the four cell centres around it, blended bilinearly over the finite ones.
Eigen::Vector2d EStarPlanner::gradient_at(const Eigen::Vector2d& p_cells) const {
  const double h = geometry_.resolution_m;
  const auto cell_gradient = [&](const CellIndex& c) -> std::optional<Eigen::Vector2d> {
    if (!geometry_.contains(c)) return std::nullopt;
    const double v = value(c);
    if (!std::isfinite(v)) return std::nullopt;
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
      const CellIndex lo{c.x - (axis == 0), c.y - (axis == 1)};
      const CellIndex hi{c.x + (axis == 0), c.y + (axis == 1)};
      const double v_lo = geometry_.contains(lo) ? value(lo) : kInfinity;
      const double v_hi = geometry_.contains(hi) ? value(hi) : kInfinity;
      if (v_lo < v && v_lo <= v_hi) g[axis] = (v - v_lo) / h;
      else if (v_hi < v) g[axis] = (v_hi - v) / h;
    }
    return g;
  };
  const double fx = p_cells.x() - 0.5, fy = p_cells.y() - 0.5;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const double tx = fx - x0, ty = fy - y0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (int dy = 0; dy <= 1; ++dy) {
    for (int dx = 0; dx <= 1; ++dx) {
      const double w = (dx ? tx : 1.0 - tx) * (dy ? ty : 1.0 - ty);
      if (const auto g = cell_gradient({x0 + dx, y0 + dy}); g && w > 0.0) {
        sum += w * *g;
        weight += w;
      }
    }
  }
  return weight > 0.0 ? Eigen::Vector2d(sum / weight) : Eigen::Vector2d::Zero();
}

bool EStarPlanner::reaches_goal(const Eigen::Vector2d& start_world_m) const {
  const CellIndex start = geometry_.cell_of(start_world_m);
  return goal_world_m_ && geometry_.contains(start) && std::isfinite(value(start));
}

std::vector<Eigen::Vector2d> EStarPlanner::extract_path(const Eigen::Vector2d& start_world_m,
                                                        const std::optional<DescentHorizon>& horizon) const {
  std::vector<Eigen::Vector2d> path;
  if (!reaches_goal(start_world_m)) return path;
  const CellIndex start = geometry_.cell_of(start_world_m);
  const double h = geometry_.resolution_m;
  const double step_m = options_.descent_step_cells * h;
  Eigen::Vector2d p = start_world_m;
  path.push_back(p);
  // A path cannot be longer than the start's value allows; the bound stops a descent that
  // circles on a plateau.
  const std::size_t max_steps = static_cast<std::size_t>(4.0 * value(start) / step_m) + 16;
  for (std::size_t k = 0; k < max_steps; ++k) {
    const CellIndex c = geometry_.cell_of(p);
    if ((p - *goal_world_m_).norm() <= step_m || (is_seed(geometry_.linear(c)))) break;
    const Eigen::Vector2d g = gradient_at(geometry_.to_cell_coordinates(p));
    Eigen::Vector2d next;
    if (g.norm() > 1e-9) {
      next = p - step_m * g.normalized();
    }
    const CellIndex n = geometry_.cell_of(next);
    if (g.norm() <= 1e-9 || !geometry_.contains(n) || !std::isfinite(value(n)) || value(n) > value(c)) {
      // The gradient leads nowhere useful (a saddle, or into a blocked cell next to a
      // corner): step to the centre of the lowest 8-neighbour instead.
      CellIndex best = c;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex m{c.x + dx, c.y + dy};
          if (geometry_.contains(m) && value(m) < value(best)) best = m;
        }
      }
      if (best == c) break;
      next = geometry_.centre_of(best);
    }
    p = next;
    path.push_back(p);
    if (horizon && !horizon->region_world_m.contains(p) &&
        (p - horizon->from_world_m).norm() >= horizon->min_distance_m) {
      return path;
    }
  }
  // From inside the seed disk the goal is in plain sight.
  path.push_back(*goal_world_m_);
  return path;
}

}  // namespace formation
