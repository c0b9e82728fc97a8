#pragma once

#include <cstdint>
#include <vector>

#include "formation/planning/grid_geometry.h"
#include "formation/planning/grid_traversal.h"

namespace formation {

/// How many marked cells each block of kBlockCells x kBlockCells cells of a fixed
/// width x height grid holds (block (0, 0) being cells [0, kBlockCells)^2): what a beam's
/// traverse_marked_blocks asks of a block.
class BlockCounts {
 public:
  static constexpr int kBlockCells = 8;

  BlockCounts(int width_cells, int height_cells)
      : columns_((width_cells + kBlockCells - 1) / kBlockCells),
        rows_((height_cells + kBlockCells - 1) / kBlockCells),
        counts_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0) {}

  /// Counts cell `c` (inside the grid) as marked (+1) or no longer (-1).
  void count(const CellIndex& c, int delta) {
    std::uint16_t& n = counts_[static_cast<std::size_t>((c.y / kBlockCells) * columns_ + c.x / kBlockCells)];
    n = static_cast<std::uint16_t>(n + delta);
  }
  /// Cell by cell through a block with a marked cell, past one without; `off_grid` for a
  /// block outside the grid.
  BlockWalk walk(const CellIndex& block, BlockWalk off_grid) const {
    if (block.x < 0 || block.y < 0 || block.x >= columns_ || block.y >= rows_) return off_grid;
    return counts_[static_cast<std::size_t>(block.y * columns_ + block.x)] != 0 ? BlockWalk::kCells
                                                                                : BlockWalk::kSkip;
  }

 private:
  int columns_;
  int rows_;
  std::vector<std::uint16_t> counts_;  // by block, row-major
};

}  // namespace formation
