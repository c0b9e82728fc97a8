#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "formation/planning/grid_geometry.h"

namespace formation {

/// The inflation's rule: a cell whose centre lies `distance_cells` from an obstacle cell's
/// centre is within a radius of `radius_cells` (both in cells; a hair's tolerance).
inline bool within_inflation(double distance_cells, double radius_cells) {
  return distance_cells * distance_cells <= radius_cells * radius_cells + 1e-9;
}

/// How a planner's obstacles grow into cell costs, in the manner of Nav2's inflation layer:
/// a cell whose centre lies within `lethal_radius_m` of an obstacle cell's centre is blocked;
/// beyond it and out to `cost_radius_m` a cell costs 1 + cost_scale exp(-cost_decay_per_m
/// (d - lethal_radius_m)) per metre crossed, so plans keep to the middle of a passage; farther
/// out it costs 1. With cost_scale 0 the profile blocks and nothing more.
struct InflationProfile {
  double lethal_radius_m = 0.0;   ///< >= 0 [m]
  double cost_radius_m = 0.0;     ///< >= lethal_radius_m [m]
  double cost_scale = 0.0;        ///< >= 0, the extra cost just outside the lethal radius
  double cost_decay_per_m = 0.0;  ///< >= 0 [1/m]

  /// Cost per metre of a cell whose centre lies `distance_m` from the nearest obstacle
  /// cell's centre: +inf within the lethal radius.
  double cost_at(double distance_m) const;

  /// A profile that blocks within `radius_m` [m] and adds no cost beyond.
  static InflationProfile blocking(double radius_m) { return {radius_m, radius_m, 0.0, 0.0}; }
};

/// The cells around obstacle cells, each with the cost the profile gives it, kept by
/// counting: every slot counts, per distance band, the obstacle cells around it, so adding
/// or removing one obstacle cell touches only its disk of cost_radius_m, and the cells
/// whose cost changed are reported for the planner to repair. Obstacles that never leave
/// (a prior map's) are not counted but given as one nearest band per slot, from a distance
/// transform. Band 0 is the lethal disk; the bands beyond are one cell wide (cell centres
/// lie at discrete distances anyway), and they never fall with distance.
class InflationField {
 public:
  /// `slot_count` slots of storage, on cells of `resolution_m` [m].
  InflationField(const InflationProfile& profile, double resolution_m, std::size_t slot_count);

  bool blocked(std::size_t slot) const { return nearest_band_[slot] == 0; }
  /// Cost per metre crossed of the cell in `slot`: +inf when blocked, >= 1 otherwise.
  double cost(std::size_t slot) const { return band_cost_[nearest_band_[slot]]; }
  /// The same in thousandths, rounded (0 when blocked): integer path costs sum exactly.
  std::int64_t milli_cost(std::size_t slot) const { return band_milli_cost_[nearest_band_[slot]]; }
  /// Forgets every obstacle counted at `slot`; the fixed obstacles' band stays.
  void clear(std::size_t slot);
  /// The farthest any disk offset reaches along either axis [cells].
  int reach_cells() const { return reach_cells_; }
  /// Obstacles that never leave, given per slot at once: the squared distance [cells^2]
  /// from the slot's cell to the nearest fixed obstacle cell, any value beyond the disk when
  /// none is near. The slot costs what a counted obstacle there would make it, and removing
  /// counted obstacles never uncovers it; none of this is reported as changed.
  void set_fixed_squared_distance(std::size_t slot, std::int64_t squared_distance_cells);

  /// Adds (`occupied`) or removes obstacle cell `c`'s contribution to the cells of its disk.
  /// `slot_of(cell)` gives the storage slot of a cell, or kNoSlot when it has none; cells
  /// whose cost changed are appended to `changed`.
  template <typename SlotOf>
  void spread(const CellIndex& c, bool occupied, const SlotOf& slot_of, std::vector<CellIndex>* changed);
  /// Adds obstacle cell `c`'s contribution to the slots `slot_of` gives, reporting nothing
  /// (slots just cleared, being counted afresh).
  template <typename SlotOf>
  void add(const CellIndex& c, const SlotOf& slot_of);

  static constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);

 private:
  struct Offset {
    CellIndex offset;
    std::uint8_t band;
  };
  std::uint16_t& count(std::size_t slot, std::uint8_t band) { return counts_[slot * band_count_ + band]; }

  std::vector<Offset> disk_;
  std::vector<double> band_cost_;  // per band, and one more for "no obstacle near": 1
  std::vector<std::int64_t> band_milli_cost_;
  std::size_t band_count_;
  std::vector<std::uint16_t> counts_;
  std::vector<std::uint8_t> nearest_band_;  // band_count_ when no obstacle is near
  std::vector<std::uint8_t> fixed_band_;    // the fixed obstacles' nearest band, likewise
  // The band of a disk offset by its squared length [cells^2], band_count_ beyond the disk.
  std::vector<std::uint8_t> band_by_squared_cells_;
  int reach_cells_ = 0;
};

template <typename SlotOf>
void InflationField::spread(const CellIndex& c, bool occupied, const SlotOf& slot_of,
                            std::vector<CellIndex>* changed) {
  const auto none = static_cast<std::uint8_t>(band_count_);
  for (const Offset& o : disk_) {
    const CellIndex n{c.x + o.offset.x, c.y + o.offset.y};
    const std::size_t slot = slot_of(n);
    if (slot == kNoSlot) continue;
    std::uint8_t& nearest = nearest_band_[slot];
    std::uint16_t& k = count(slot, o.band);
    if (occupied) {
      ++k;
      if (o.band < nearest) {
        nearest = o.band;
        changed->push_back(n);
      }
    } else if (--k == 0 && o.band == nearest) {
      std::uint8_t next = o.band;
      while (next < none && count(slot, next) == 0) ++next;
      next = std::min(next, fixed_band_[slot]);
      if (next == nearest) continue;
      nearest = next;
      changed->push_back(n);
    }
  }
}

template <typename SlotOf>
void InflationField::add(const CellIndex& c, const SlotOf& slot_of) {
  for (const Offset& o : disk_) {
    const std::size_t slot = slot_of(CellIndex{c.x + o.offset.x, c.y + o.offset.y});
    if (slot == kNoSlot) continue;
    ++count(slot, o.band);
    nearest_band_[slot] = std::min(nearest_band_[slot], o.band);
  }
}

}  // namespace formation
