#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "formation/planning/grid_geometry.h"

namespace formation {

/// A square window of size x size cells that moves over an unbounded, world-anchored
/// grid. World cell (i, j) covers [i r, (i+1) r) x [j r, (j+1) r) for resolution r, and is
/// stored at slot (i mod size, j mod size): moving the window reuses the slots of the cells
/// it leaves for the cells it enters, and every cell that stays keeps its slot, its data
/// and its place in the world.
class RollingWindow {
 public:
  RollingWindow(int size_cells, double resolution_m) : size_(size_cells), resolution_m_(resolution_m) {}

  int size() const { return size_; }
  double resolution_m() const { return resolution_m_; }
  std::size_t slot_count() const { return static_cast<std::size_t>(size_) * static_cast<std::size_t>(size_); }

  /// World cell with the smallest indices inside the window.
  const CellIndex& min_cell() const { return min_cell_; }
  void set_min_cell(const CellIndex& min_cell) {
    min_cell_ = min_cell;
    min_slot_ = {wrap(min_cell.x), wrap(min_cell.y)};
  }

  bool contains(const CellIndex& world_cell) const {
    return world_cell.x >= min_cell_.x && world_cell.y >= min_cell_.y && world_cell.x < min_cell_.x + size_ &&
           world_cell.y < min_cell_.y + size_;
  }
  /// Storage slot of a world cell (meaningful only for cells inside the window).
  std::size_t slot(const CellIndex& world_cell) const {
    return static_cast<std::size_t>(wrap_from(world_cell.y, min_cell_.y, min_slot_.y)) * static_cast<std::size_t>(size_) +
           static_cast<std::size_t>(wrap_from(world_cell.x, min_cell_.x, min_slot_.x));
  }
  /// The world cell of point p [m].
  CellIndex cell_of(const Eigen::Vector2d& p_world_m) const {
    return {static_cast<int>(std::floor(p_world_m.x() / resolution_m_)),
            static_cast<int>(std::floor(p_world_m.y() / resolution_m_))};
  }
  /// Centre of a world cell [m].
  Eigen::Vector2d centre_of(const CellIndex& world_cell) const {
    return resolution_m_ * Eigen::Vector2d(world_cell.x + 0.5, world_cell.y + 0.5);
  }
  /// The min cell that centres the window on p.
  CellIndex min_cell_centred_on(const Eigen::Vector2d& p_world_m) const {
    const CellIndex c = cell_of(p_world_m);
    return {c.x - size_ / 2, c.y - size_ / 2};
  }

 private:
  int wrap(int v) const {
    const int m = v % size_;
    return m < 0 ? m + size_ : m;
  }
  // wrap(v), counted on from the window's min cell (min, whose wrap is min_slot): the
  // planners ask for cells inside the window, and this needs no division for them.
  int wrap_from(int v, int min, int min_slot) const {
    const int offset = v - min;
    if (offset < 0 || offset >= size_) return wrap(v);
    const int m = min_slot + offset;
    return m >= size_ ? m - size_ : m;
  }

  int size_;
  double resolution_m_;
  CellIndex min_cell_;
  CellIndex min_slot_;  ///< wrap of min_cell_, per axis
};

}  // namespace formation
