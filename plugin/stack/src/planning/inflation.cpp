#include "formation/planning/inflation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace formation {

double InflationProfile::cost_at(double distance_m) const {
  if (distance_m <= lethal_radius_m) return std::numeric_limits<double>::infinity();
  if (distance_m > cost_radius_m) return 1.0;
  return 1.0 + cost_scale * std::exp(-cost_decay_per_m * (distance_m - lethal_radius_m));
}

InflationField::InflationField(const InflationProfile& profile, double resolution_m, std::size_t slot_count) {
  const double h = resolution_m;
  const double lethal_cells = profile.lethal_radius_m / h;
  // Cost bands only where there is a cost to give.
  const double cost_cells = profile.cost_scale > 0.0 ? std::max(lethal_cells, profile.cost_radius_m / h) : lethal_cells;
  const int cost_bands = std::min(254, static_cast<int>(std::ceil(cost_cells - lethal_cells - 1e-9)));
  band_count_ = static_cast<std::size_t>(1 + std::max(0, cost_bands));
  band_cost_.assign(band_count_ + 1, 1.0);
  band_cost_[0] = std::numeric_limits<double>::infinity();
  std::vector<double> band_nearest_m(band_count_, std::numeric_limits<double>::infinity());
  const int reach = static_cast<int>(std::ceil(cost_cells));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d_cells = std::hypot(dx, dy);
      int band;
      if (within_inflation(d_cells, lethal_cells)) {
        band = 0;
      } else if (within_inflation(d_cells, cost_cells)) {
        band = std::clamp(static_cast<int>(std::ceil(d_cells - lethal_cells - 1e-9)), 1, cost_bands);
      } else {
        continue;
      }
      disk_.push_back({{dx, dy}, static_cast<std::uint8_t>(band)});
      band_nearest_m[band] = std::min(band_nearest_m[band], d_cells * h);
    }
  }
  // A band costs what its nearest cells cost: the cost never falls short of the profile's.
  for (std::size_t b = 1; b < band_count_; ++b) {
    if (std::isfinite(band_nearest_m[b])) band_cost_[b] = std::max(1.0, profile.cost_at(band_nearest_m[b]));
  }
  band_milli_cost_.assign(band_cost_.size(), 0);
  for (std::size_t b = 1; b < band_cost_.size(); ++b) band_milli_cost_[b] = std::llround(1000.0 * band_cost_[b]);
  counts_.assign(slot_count * band_count_, 0);
  const auto none = static_cast<std::uint8_t>(band_count_);
  nearest_band_.assign(slot_count, none);
  fixed_band_.assign(slot_count, none);

  // A fixed obstacle's band is read off its squared distance: the nearest one, by that, must
  // give the nearest band, as the disk's bands never fall with distance.
  for (const Offset& o : disk_) reach_cells_ = std::max({reach_cells_, std::abs(o.offset.x), std::abs(o.offset.y)});
  band_by_squared_cells_.assign(static_cast<std::size_t>(2 * reach_cells_ * reach_cells_ + 1), none);
  for (const Offset& o : disk_) {
    std::uint8_t& band = band_by_squared_cells_[o.offset.x * o.offset.x + o.offset.y * o.offset.y];
    band = std::min(band, o.band);
  }
  std::uint8_t lowest_beyond = 0;
  for (std::size_t s = 0; s < band_by_squared_cells_.size(); ++s) {
    std::uint8_t& band = band_by_squared_cells_[s];
    const bool sum_of_squares = [&] {
      for (int x = 0; x * x <= static_cast<int>(s); ++x) {
        const int rest = static_cast<int>(s) - x * x;
        const int y = static_cast<int>(std::lround(std::sqrt(rest)));
        if (y * y == rest) return true;
      }
      return false;
    }();
    if (!sum_of_squares) continue;  // no two cell centres lie at this distance
    if (band < lowest_beyond) throw std::logic_error("inflation bands fall with distance");
    lowest_beyond = band;
  }
}

void InflationField::clear(std::size_t slot) {
  std::fill_n(counts_.begin() + static_cast<std::ptrdiff_t>(slot * band_count_), band_count_, std::uint16_t{0});
  nearest_band_[slot] = fixed_band_[slot];
}

void InflationField::set_fixed_squared_distance(std::size_t slot, std::int64_t squared_distance_cells) {
  const auto none = static_cast<std::uint8_t>(band_count_);
  const std::uint8_t band = squared_distance_cells < static_cast<std::int64_t>(band_by_squared_cells_.size())
                                ? band_by_squared_cells_[static_cast<std::size_t>(squared_distance_cells)]
                                : none;
  fixed_band_[slot] = band;
  nearest_band_[slot] = std::min(nearest_band_[slot], band);
}

}  // namespace formation
