#include "formation/planning/dstar_lite.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {
namespace {

constexpr DStarLite::Cost kNotQueued = -1;
constexpr DStarLite::Cost kInf = DStarLite::kInfiniteCost;

// Addition that keeps infinity infinite.
DStarLite::Cost add(DStarLite::Cost a, DStarLite::Cost b) { return (a >= kInf || b >= kInf) ? kInf : a + b; }

}  // namespace

DStarLite::DStarLite(const LocalObstacleMap& map)
    : map_(map),
      window_(map.window()),
      g_(window_.slot_count(), kInf),
      rhs_(window_.slot_count(), kInf),
      queued_key_(window_.slot_count(), Key{kNotQueued, kNotQueued}),
      updated_in_batch_(window_.slot_count(), 0) {}

double DStarLite::to_metres(Cost cost) const {
  if (cost >= kInf) return std::numeric_limits<double>::infinity();
  return static_cast<double>(cost) * window_.resolution_m() / static_cast<double>(kSideCost);
}

CellIndex DStarLite::world_cell_of_slot(std::size_t slot) const {
  const int n = window_.size();
  const int sx = static_cast<int>(slot % static_cast<std::size_t>(n));
  const int sy = static_cast<int>(slot / static_cast<std::size_t>(n));
  const auto unwrap = [n](int s, int min) { return min + (((s - min) % n) + n) % n; };
  return {unwrap(sx, window_.min_cell().x), unwrap(sy, window_.min_cell().y)};
}

DStarLite::Cost DStarLite::heuristic(const CellIndex& a, const CellIndex& b) const {
  // Octile distance with the integer costs: admissible and consistent.
  const Cost dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  return kSideCost * std::max(dx, dy) + (kDiagonalCost - kSideCost) * std::min(dx, dy);
}

DStarLite::Key DStarLite::calculate_key(const CellIndex& c) const {
  const std::size_t s = window_.slot(c);
  const Cost m = std::min(g_[s], rhs_[s]);
  return {add(add(m, heuristic(start_, c)), km_), m};
}

DStarLite::Neighbourhood DStarLite::neighbourhood(const CellIndex& centre) const {
  Neighbourhood around;
  const CellIndex& min = window_.min_cell();
  const int size = window_.size();
  for (int dy = -1; dy <= 1; ++dy) {
    const int y = centre.y + dy;
    const bool row_inside = y >= min.y && y < min.y + size;
    for (int dx = -1; dx <= 1; ++dx) {
      const int k = 3 * (dy + 1) + (dx + 1);
      const int x = centre.x + dx;
      around.inside[k] = row_inside && x >= min.x && x < min.x + size;
      if (!around.inside[k]) continue;
      around.slot[k] = window_.slot({x, y});
      around.blocked[k] = map_.slot_blocked(around.slot[k]);
      // In integers, so that equal paths cost exactly the same whatever the order of sums.
      if (!around.blocked[k]) around.milli_cost[k] = map_.slot_milli_cost(around.slot[k]);
    }
  }
  return around;
}

DStarLite::Cost DStarLite::edge_cost(const Neighbourhood& around, int k) {
  constexpr int kCentre = 4;
  if (!around.inside[kCentre] || !around.inside[k] || around.blocked[kCentre] || around.blocked[k]) return kInf;
  const int dx = k % 3 - 1, dy = k / 3 - 1;
  if (dx != 0 && dy != 0) {
    // No cutting the corner of a blocked cell: both side cells must be free.
    if (around.blocked[kCentre + dx] || around.blocked[kCentre + 3 * dy]) return kInf;
    return kDiagonalCost * (around.milli_cost[kCentre] + around.milli_cost[k]) / 2000;
  }
  return kSideCost * (around.milli_cost[kCentre] + around.milli_cost[k]) / 2000;
}

DStarLite::Cost DStarLite::cost_through(const Neighbourhood& around, int k) const {
  return add(edge_cost(around, k), g_[around.slot[k]]);
}

DStarLite::Neighbours DStarLite::neighbours(const CellIndex& c) const {
  Neighbours out;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const CellIndex n{c.x + dx, c.y + dy};
      if (window_.contains(n)) out.cells[out.count++] = n;
    }
  }
  return out;
}

void DStarLite::push(const CellIndex& c) {
  const Key key = calculate_key(c);
  const std::size_t s = window_.slot(c);
  queued_key_[s] = key;
  heap_.push_back({key, static_cast<std::uint32_t>(s)});
  std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
}

void DStarLite::update_vertex(const CellIndex& c) {
  const std::size_t s = window_.slot(c);
  if (!goal_ || c != *goal_) {
    Cost best = kInf;
    const Neighbourhood around = neighbourhood(c);
    if (!around.blocked[4]) {
      for (int k = 0; k < 9; ++k) {
        if (k != 4 && around.inside[k]) best = std::min(best, cost_through(around, k));
      }
    }
    rhs_[s] = best;
  }
  queued_key_[s] = Key{kNotQueued, kNotQueued};  // any queued entry is now outdated
  if (g_[s] != rhs_[s]) push(c);
}

void DStarLite::begin_batch() {
  if (++batch_ == 0) {  // the counter wrapped: no slot may look updated in the new batch
    std::fill(updated_in_batch_.begin(), updated_in_batch_.end(), 0);
    batch_ = 1;
  }
}

void DStarLite::update_vertex_once(const CellIndex& c) {
  std::uint32_t& mark = updated_in_batch_[window_.slot(c)];
  if (mark == batch_) return;
  mark = batch_;
  update_vertex(c);
}

void DStarLite::reset_slot(std::size_t slot) {
  g_[slot] = kInf;
  rhs_[slot] = kInf;
  queued_key_[slot] = Key{kNotQueued, kNotQueued};
}

void DStarLite::set_goal(const CellIndex& goal) {
  std::fill(g_.begin(), g_.end(), kInf);
  std::fill(rhs_.begin(), rhs_.end(), kInf);
  std::fill(queued_key_.begin(), queued_key_.end(), Key{kNotQueued, kNotQueued});
  heap_.clear();
  km_ = 0;
  last_start_.reset();
  goal_ = goal;
  start_ = goal;
  rhs_[window_.slot(goal)] = 0;
  push(goal);
}

void DStarLite::update_with_neighbours(const std::vector<CellIndex>& cells) {
  for (const CellIndex& c : cells) {
    if (!window_.contains(c)) continue;
    update_vertex_once(c);
    for (const CellIndex& n : neighbours(c)) update_vertex_once(n);
  }
}

void DStarLite::cells_changed(const std::vector<CellIndex>& cells) {
  if (!goal_) return;
  begin_batch();
  update_with_neighbours(cells);
}

void DStarLite::window_moved(const std::vector<CellIndex>& entered) {
  for (const CellIndex& c : entered) reset_slot(window_.slot(c));
  if (!goal_) return;
  if (!window_.contains(*goal_)) {
    goal_.reset();
    heap_.clear();
    return;
  }
  // The cells that entered are new vertices, and the cells along the window's edge lost
  // the neighbours that left: both get their lookahead recomputed.
  begin_batch();
  update_with_neighbours(entered);
  const CellIndex min = window_.min_cell();
  const int n = window_.size();
  for (int k = 0; k < n; ++k) {
    update_vertex_once({min.x + k, min.y});
    update_vertex_once({min.x + k, min.y + n - 1});
    update_vertex_once({min.x, min.y + k});
    update_vertex_once({min.x + n - 1, min.y + k});
  }
}

double DStarLite::plan(const CellIndex& start, std::size_t* expanded) {
  std::size_t count = 0;
  if (!goal_ || !window_.contains(start)) {
    if (expanded) *expanded = 0;
    return std::numeric_limits<double>::infinity();
  }
  if (last_start_) km_ += heuristic(*last_start_, start);
  last_start_ = start;
  start_ = start;
  const std::size_t start_slot = window_.slot(start);
  while (!heap_.empty()) {
    const Entry top = heap_.front();
    // Outdated entries (the cell was updated since) are dropped as they surface.
    if (!(queued_key_[top.slot] == top.key)) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
      heap_.pop_back();
      continue;
    }
    if (!(top.key < calculate_key(start)) && rhs_[start_slot] == g_[start_slot]) break;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
    heap_.pop_back();
    queued_key_[top.slot] = Key{kNotQueued, kNotQueued};
    const CellIndex u = world_cell_of_slot(top.slot);
    const Key new_key = calculate_key(u);
    ++count;
    if (top.key < new_key) {
      push(u);
    } else if (g_[top.slot] > rhs_[top.slot]) {
      g_[top.slot] = rhs_[top.slot];
      for (const CellIndex& n : neighbours(u)) update_vertex(n);
    } else {
      g_[top.slot] = kInf;
      update_vertex(u);
      for (const CellIndex& n : neighbours(u)) update_vertex(n);
    }
  }
  if (expanded) *expanded = count;
  return to_metres(rhs_[start_slot]);
}

std::vector<Eigen::Vector2d> DStarLite::path() const {
  std::vector<Eigen::Vector2d> out;
  if (!goal_ || !last_start_ || !window_.contains(start_)) return out;
  CellIndex c = start_;
  if (rhs_[window_.slot(c)] >= kInf) return out;
  out.push_back(window_.centre_of(c));
  const std::size_t limit = window_.slot_count();
  while (c != *goal_ && out.size() <= limit) {
    CellIndex best = c;
    Cost best_cost = kInf;
    const Neighbourhood around = neighbourhood(c);
    for (int k = 0; k < 9; ++k) {
      if (k == 4 || !around.inside[k]) continue;
      const Cost cost = cost_through(around, k);
      if (cost < best_cost) {
        best_cost = cost;
        best = neighbour(c, k);
      }
    }
    if (best == c || best_cost >= kInf) return {};
    c = best;
    out.push_back(window_.centre_of(c));
  }
  return out;
}

double DStarLite::cost_to_goal(const CellIndex& cell) const {
  return window_.contains(cell) ? to_metres(g_[window_.slot(cell)]) : std::numeric_limits<double>::infinity();
}

}  // namespace formation
