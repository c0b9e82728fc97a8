#include "formation/planning/inflation.h"

#include <cmath>

namespace formation {

std::vector<CellIndex> inflation_disk(double radius_m, double resolution_m) {
  const double radius_cells = radius_m / resolution_m;
  const int reach = static_cast<int>(std::ceil(radius_cells));
  std::vector<CellIndex> disk;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (within_inflation(std::hypot(dx, dy), radius_cells)) disk.push_back({dx, dy});
    }
  }
  return disk;
}

}  // namespace formation
