#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "formation/planning/grid_geometry.h"

namespace formation {

/// Visits, in order, every cell a segment passes through, on an unbounded grid of square
/// cells of `resolution_m` whose cell (0, 0) has its lower-left corner at `grid_origin_m`
/// (Amanatides and Woo's traversal: each cell once, exactly, with no sampling step). The
/// segment starts at `from_world_m` and runs `length_m` along the unit `direction`.
/// `visit(cell, t_enter_m)` gets each cell and the distance along the segment at which the
/// segment enters it (0 for the first); returning false stops the traversal.
template <typename Visit>
void traverse_cells(const Eigen::Vector2d& grid_origin_m, double resolution_m, const Eigen::Vector2d& from_world_m,
                    const Eigen::Vector2d& direction, double length_m, const Visit& visit) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d p = (from_world_m - grid_origin_m) / resolution_m;  // in cells
  CellIndex cell{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
  const int step_x = direction.x() > 0.0 ? 1 : -1, step_y = direction.y() > 0.0 ? 1 : -1;
  const auto first_crossing = [](double position, double d, int c) {
    if (std::abs(d) < 1e-15) return std::numeric_limits<double>::infinity();
    return ((d > 0.0 ? c + 1.0 : static_cast<double>(c)) - position) / d;
  };
  // Distances along the segment, in cells, to the next vertical and horizontal boundary.
  double next_x = first_crossing(p.x(), direction.x(), cell.x);
  double next_y = first_crossing(p.y(), direction.y(), cell.y);
  const double delta_x = std::abs(direction.x()) < 1e-15 ? kInfinity : 1.0 / std::abs(direction.x());
  const double delta_y = std::abs(direction.y()) < 1e-15 ? kInfinity : 1.0 / std::abs(direction.y());
  const double length_cells = length_m / resolution_m;
  double t = 0.0;
  while (t <= length_cells) {
    if (!visit(cell, t * resolution_m)) return;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      cell.x += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      cell.y += step_y;
    }
  }
}

/// What a block walk does in one block of cells (traverse_marked_blocks).
enum class BlockWalk {
  kSkip,   ///< nothing to visit in this block: pass it in one step
  kCells,  ///< visit its cells
  kStop,   ///< end the walk
};

/// traverse_cells through the cells of the blocks that hold something to visit. The grid's
/// cells are grouped in square blocks of `block_cells` x `block_cells`, block (0, 0) being
/// cells [0, block_cells)^2. The segment walks blocks, asks `walk(block)` what to do in
/// each, and walks cell by cell through those that say kCells; `visit(cell, t_enter_m)` as
/// in traverse_cells, returning false to stop. The cells visited in a block are those
/// traverse_cells visits there, but for a segment within rounding of a cell's corner or
/// ending within rounding of a cell's boundary.
template <typename Walk, typename Visit>
void traverse_marked_blocks(const Eigen::Vector2d& grid_origin_m, double resolution_m, int block_cells,
                            const Eigen::Vector2d& from_world_m, const Eigen::Vector2d& direction, double length_m,
                            const Walk& walk, const Visit& visit) {
  traverse_cells(grid_origin_m, resolution_m * block_cells, from_world_m, direction, length_m,
                 [&](const CellIndex& block, double t_block_m) {
                   const BlockWalk what = walk(block);
                   if (what != BlockWalk::kCells) return what == BlockWalk::kSkip;
                   // Cell by cell through this block. The walk starts on the block's boundary,
                   // where rounding may place its first cell in the block before: only a cell
                   // outside the block after one inside ends it (or two outside before any inside).
                   bool inside = false, stopped = false;
                   int outside = 0;
                   const CellIndex low{block.x * block_cells, block.y * block_cells};
                   traverse_cells(grid_origin_m, resolution_m, from_world_m + t_block_m * direction, direction,
                                  length_m - t_block_m, [&](const CellIndex& c, double t_m) {
                                    const bool in_block = c.x >= low.x && c.x < low.x + block_cells && c.y >= low.y &&
                                                          c.y < low.y + block_cells;
                                    if (!in_block) return !inside && ++outside < 3;
                                    inside = true;
                                    if (visit(c, t_block_m + t_m)) return true;
                                    stopped = true;
                                    return false;
                                  });
                   return !stopped;
                 });
}

}  // namespace formation
