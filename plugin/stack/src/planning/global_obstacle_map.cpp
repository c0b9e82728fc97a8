#include "formation/planning/global_obstacle_map.h"

#include "formation/planning/grid_traversal.h"
#include "formation/planning/scan_rays.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {
namespace {

constexpr int kMaxScore = 3;
constexpr int kObstacleScore = 2;

}  // namespace

GlobalObstacleMap::GlobalObstacleMap(const OccupancyGrid& prior, const InflationProfile& inflation,
                                     double prior_wall_tolerance_m, double range_m)
    : prior_(prior),
      inflated_(prior, inflation),
      score_(prior.geometry().cell_count(), 0),
      scored_in_block_(prior.geometry().width, prior.geometry().height),
      tolerance_cells_(std::max(1, static_cast<int>(std::ceil(prior_wall_tolerance_m / prior.geometry().resolution_m - 1e-9)))),
      range_m_(range_m),
      lethal_radius_m_(inflation.lethal_radius_m) {}

std::vector<std::uint8_t> GlobalObstacleMap::obstacle_mask() const {
  const GridGeometry& g = geometry();
  std::vector<std::uint8_t> mask(g.cell_count(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = inflated_.occupied(g.from_linear(i)) ? 1 : 0;
  return mask;
}

std::vector<CellIndex> GlobalObstacleMap::costed_cells() const {
  std::vector<CellIndex> cells;
  const GridGeometry& g = geometry();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (inflated_.cost({x, y}) != 1.0) cells.push_back({x, y});
    }
  }
  return cells;
}

void GlobalObstacleMap::add_evidence(const CellIndex& c, int delta, std::vector<CellIndex>* changed) {
  const GridGeometry& g = geometry();
  if (!g.contains(c) || prior_.occupied(c)) return;
  if (delta > 0) {
    // A return next to a known wall is that wall, seen across a cell boundary or a little
    // off where the map has it.
    const int r = tolerance_cells_;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const CellIndex n{c.x + dx, c.y + dy};
        if (g.contains(n) && prior_.occupied(n)) return;
      }
    }
  }
  std::int8_t& score = score_[g.linear(c)];
  const int updated = std::clamp(score + delta, 0, kMaxScore);
  if (updated == score) return;
  if ((score == 0) != (updated == 0)) scored_in_block_.count(c, updated == 0 ? -1 : +1);
  score = static_cast<std::int8_t>(updated);
  if (updated >= kObstacleScore && !inflated_.occupied(c)) inflated_.set_occupied(c, true, changed);
  if (updated == 0 && inflated_.occupied(c)) inflated_.set_occupied(c, false, changed);
}

void GlobalObstacleMap::integrate(const LaserScan& scan, const Pose2& T_world_robot, std::vector<CellIndex>* changed) {
  const GridGeometry& g = geometry();
  for_each_scan_ray(scan, T_world_robot, [&](const ScanRay& ray) {
    // Beyond range_m_ the beam is not used: a return there is as if there were none.
    const bool marks = ray.ends_on_return && ray.length_m <= range_m_;
    const double length_m = std::min(ray.length_m, range_m_);
    const CellIndex hit_cell = g.cell_of(ray.origin_world_m + length_m * ray.direction_world);
    // Cells the beam crossed, up to a cell short of the return, lose evidence.
    const double clear_until = length_m - (marks ? g.resolution_m : 0.0);
    if (clear_until > 0.0) {
      // A cell with no evidence has none to lose: most blocks a beam crosses hold none.
      traverse_marked_blocks(
          g.origin_world_m, g.resolution_m, BlockCounts::kBlockCells, ray.origin_world_m, ray.direction_world,
          clear_until, [&](const CellIndex& block) { return scored_in_block_.walk(block, BlockWalk::kSkip); },
          [&](const CellIndex& c, double) {
            if (c != hit_cell && g.contains(c) && score_[g.linear(c)] != 0) add_evidence(c, -1, changed);
            return true;
          });
    }
    if (marks) add_evidence(hit_cell, +1, changed);
  });
}

}  // namespace formation
