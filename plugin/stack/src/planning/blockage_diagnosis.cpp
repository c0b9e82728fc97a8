#include "formation/planning/blockage_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "formation/planning/inflation.h"

namespace formation {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kStartPatch = 2;  // the planner starts from the best cell within two of the leader's

// Each cell's distance to the nearest obstacle cell's centre [m], up to cap_m (cells
// farther get cap_m): nearest sites spread from the obstacles, best first.
std::vector<double> clearances_m(const GridGeometry& g, const std::vector<std::uint8_t>& obstacle, double cap_m) {
  const std::size_t n = g.cell_count();
  std::vector<double> d2(n, cap_m * cap_m);
  std::vector<std::size_t> site(n, n);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t i = 0; i < n; ++i) {
    if (!obstacle[i]) continue;
    d2[i] = 0.0;
    site[i] = i;
    queue.push({0.0, i});
  }
  while (!queue.empty()) {
    const auto [dist2, i] = queue.top();
    queue.pop();
    if (dist2 > d2[i]) continue;
    const CellIndex c = g.from_linear(i);
    const CellIndex s = g.from_linear(site[i]);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex m{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !g.contains(m)) continue;
        const double ex = (m.x - s.x) * g.resolution_m, ey = (m.y - s.y) * g.resolution_m;
        const double e2 = ex * ex + ey * ey;
        const std::size_t j = g.linear(m);
        if (e2 < d2[j]) {
          d2[j] = e2;
          site[j] = site[i];
          queue.push({e2, j});
        }
      }
    }
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = std::sqrt(d2[i]);
  return out;
}

// The free cells joined to `from` by edges, and their bounding box.
struct Region {
  std::size_t cells = 0;
  CellIndex min, max;
};
Region region_of(const GridGeometry& g, const std::vector<std::uint8_t>& obstacle, const CellIndex& from) {
  Region r{0, from, from};
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::vector<CellIndex> stack{from};
  seen[g.linear(from)] = 1;
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    ++r.cells;
    r.min = {std::min(r.min.x, c.x), std::min(r.min.y, c.y)};
    r.max = {std::max(r.max.x, c.x), std::max(r.max.y, c.y)};
    for (const CellIndex& m : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                               CellIndex{c.x, c.y - 1}}) {
      if (!g.contains(m) || obstacle[g.linear(m)] || seen[g.linear(m)]) continue;
      seen[g.linear(m)] = 1;
      stack.push_back(m);
    }
  }
  return r;
}

}  // namespace

PlanBlockage find_plan_blockage(const GridGeometry& g, const std::vector<std::uint8_t>& obstacle,
                                 const Eigen::Vector2d& start_world_m, const Eigen::Vector2d& goal_world_m,
                               double inflation_radius_m) {
  PlanBlockage b;
  b.from_world_m = start_world_m;
  b.inflation_radius_m = inflation_radius_m;
  b.needed_width_m = 2.0 * inflation_radius_m + g.resolution_m;
  const std::vector<double> clearance = clearances_m(g, obstacle, inflation_radius_m + 2.0);
  const CellIndex start = g.cell_of(start_world_m), goal = g.cell_of(goal_world_m);
  // The widest way: each cell's best least clearance over paths from where the planner
  // starts: the leader's cell, or, when that is inside the inflation, any cell within two.
  const std::size_t n = g.cell_count();
  const auto open = [&](std::size_t i) {
    return !within_inflation(clearance[i] / g.resolution_m, inflation_radius_m / g.resolution_m);
  };
  std::vector<double> best(n, -kInfinity);
  std::vector<std::size_t> parent(n, n);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry> queue;  // largest first; equal values by larger index, deterministically
  const int patch = open(g.linear(start)) ? 0 : kStartPatch;
  for (int dy = -patch; dy <= patch; ++dy) {
    for (int dx = -patch; dx <= patch; ++dx) {
      const CellIndex c{start.x + dx, start.y + dy};
      if (!g.contains(c) || obstacle[g.linear(c)]) continue;
      best[g.linear(c)] = clearance[g.linear(c)];
      queue.push({best[g.linear(c)], g.linear(c)});
    }
  }
  const std::size_t goal_index = g.linear(goal);
  while (!queue.empty()) {
    const auto [value, i] = queue.top();
    queue.pop();
    if (value < best[i]) continue;
    if (i == goal_index) break;
    const CellIndex c = g.from_linear(i);
    for (const CellIndex& m : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                               CellIndex{c.x, c.y - 1}}) {
      if (!g.contains(m) || obstacle[g.linear(m)]) continue;
      const std::size_t j = g.linear(m);
      const double through = std::min(value, clearance[j]);
      if (through > best[j]) {
        best[j] = through;
        parent[j] = i;
        queue.push({through, j});
      }
    }
  }

  if (best[goal_index] == -kInfinity) {
    const Region goal_region = region_of(g, obstacle, goal);
    Region start_region{0, start, start};
    for (std::size_t i = 0; i < n; ++i) {
      if (best[i] == -kInfinity) continue;
      const CellIndex c = g.from_linear(i);
      ++start_region.cells;
      start_region.min = {std::min(start_region.min.x, c.x), std::min(start_region.min.y, c.y)};
      start_region.max = {std::max(start_region.max.x, c.x), std::max(start_region.max.y, c.y)};
    }
    const bool goal_smaller = goal_region.cells <= start_region.cells;
    const Region& r = goal_smaller ? goal_region : start_region;
    b.kind = goal_smaller ? PlanBlockage::Kind::kGoalEnclosed : PlanBlockage::Kind::kStartEnclosed;
    b.region_min_world_m = g.centre_of(r.min) - Eigen::Vector2d::Constant(0.5 * g.resolution_m);
    b.region_max_world_m = g.centre_of(r.max) + Eigen::Vector2d::Constant(0.5 * g.resolution_m);
    b.where_world_m = 0.5 * (b.region_min_world_m + b.region_max_world_m);
    b.blocks_plan = true;
    return b;
  }

  // The narrowest cell on the widest way, the one nearest the start among equals.
  std::size_t narrowest = goal_index;
  for (std::size_t i = goal_index; i != n; i = parent[i]) {
    if (clearance[i] <= clearance[narrowest]) narrowest = i;
  }
  b.kind = PlanBlockage::Kind::kNarrowGap;
  b.where_world_m = g.centre_of(g.from_linear(narrowest));
  b.clearance_m = clearance[narrowest];
  b.gap_width_m = std::max(0.0, 2.0 * b.clearance_m - g.resolution_m);
  b.blocks_plan = !open(narrowest);
  return b;
}

}  // namespace formation
