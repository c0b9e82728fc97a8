#include "formation/planning/inflation.h"

#include <cmath>

namespace formation {

std::vector<CellIndex> inflation_disk(double radius_m, double resolution_m) {
  const double radius_cells = radius_m / resolution_m;
  const int reach = static_cast<int>(std::ceil(radius_cells));
  std::vector<CellIndex> disk;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy <= radius_cells * radius_cells + 1e-9) disk.push_back({dx, dy});
    }
  }
  return disk;
}

}  // namespace formation
