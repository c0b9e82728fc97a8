#include "formation/planning/local_obstacle_map.h"

#include <cmath>

namespace formation {

LocalObstacleMap::LocalObstacleMap(int size_cells, double resolution_m, double inflation_radius_m)
    : window_(size_cells, resolution_m),
      counts_(window_.slot_count(), 0),
      occupied_(window_.slot_count(), 0) {
  const double radius_cells = inflation_radius_m / resolution_m;
  const int reach = static_cast<int>(std::ceil(radius_cells));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy <= radius_cells * radius_cells + 1e-9) disk_.push_back({dx, dy});
    }
  }
}

void LocalObstacleMap::set_occupied(const CellIndex& c, bool occupied, std::vector<CellIndex>* flipped) {
  if (!window_.contains(c)) return;
  std::uint8_t& state = occupied_[window_.slot(c)];
  if ((state != 0) == occupied) return;
  state = occupied ? 1 : 0;
  for (const CellIndex& offset : disk_) {
    const CellIndex n{c.x + offset.x, c.y + offset.y};
    if (!window_.contains(n)) continue;
    std::uint16_t& count = counts_[window_.slot(n)];
    if (occupied) {
      if (count++ == 0) flipped->push_back(n);
    } else {
      if (--count == 0) flipped->push_back(n);
    }
  }
}

void LocalObstacleMap::move_to(const CellIndex& min_cell, std::vector<CellIndex>* flipped,
                               std::vector<CellIndex>* entered) {
  const CellIndex old_min = window_.min_cell();
  if (old_min == min_cell) return;
  const int n = window_.size();
  RollingWindow next = window_;
  next.set_min_cell(min_cell);
  // Forget the occupied cells that leave, while they are still inside the old window, so
  // the counts of the cells that stay lose their contribution.
  std::vector<CellIndex> leaving_flips;
  for (int y = old_min.y; y < old_min.y + n; ++y) {
    for (int x = old_min.x; x < old_min.x + n; ++x) {
      const CellIndex c{x, y};
      if (!next.contains(c) && occupied(c)) set_occupied(c, false, &leaving_flips);
    }
  }
  // The slots of the cells that left now hold the cells that enter: reset them.
  window_ = next;
  for (int y = min_cell.y; y < min_cell.y + n; ++y) {
    for (int x = min_cell.x; x < min_cell.x + n; ++x) {
      const CellIndex c{x, y};
      if (x >= old_min.x && y >= old_min.y && x < old_min.x + n && y < old_min.y + n) continue;
      counts_[window_.slot(c)] = 0;
      occupied_[window_.slot(c)] = 0;
      entered->push_back(c);
    }
  }
  for (const CellIndex& c : leaving_flips) {
    if (window_.contains(c)) flipped->push_back(c);
  }
}

void LocalObstacleMap::integrate(const LaserScan& scan, const Pose2& T_world_robot,
                                 std::vector<CellIndex>* flipped) {
  const Pose2 T_world_sensor = T_world_robot.compose(scan.T_robot_sensor);
  const Eigen::Vector2d origin = T_world_sensor.translation_m;
  const double step_m = 0.5 * window_.resolution_m();
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double range = scan.ranges_m[k];
    if (!std::isfinite(range) || range < scan.min_range_m || range < 0.0) continue;
    const bool is_return = range < scan.max_range_m;
    const double length = is_return ? range : scan.max_range_m;
    const double angle = T_world_sensor.heading_rad + scan.beam_angle_rad(k);
    if (!std::isfinite(angle)) continue;
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d hit = origin + length * direction;
    const CellIndex hit_cell = window_.cell_of(hit);
    // Clear the cells the beam crossed, stopping a cell short of the return so a wall
    // seen at a grazing angle is not erased by its own beams.
    const double clear_until = is_return ? length - 1.5 * window_.resolution_m() : length;
    for (double s = 0.0; s < clear_until; s += step_m) {
      const CellIndex c = window_.cell_of(origin + s * direction);
      if (!window_.contains(c)) break;
      if (c != hit_cell) set_occupied(c, false, flipped);
    }
    if (is_return) set_occupied(hit_cell, true, flipped);
  }
}

}  // namespace formation
