#include "harness/scenario/quick_scenario.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "formation/common/angle.h"
#include "formation/config/load_formation_config.h"
#include "formation/maps/load_map.h"
#include "harness/scenario/load_scenario.h"
#include "harness/scenario/time_budget.h"

namespace harness {
namespace {

std::vector<Eigen::Vector2d> offsets(QuickShape shape, int robots, double spacing) {
  std::vector<Eigen::Vector2d> o{{0.0, 0.0}};
  for (int k = 1; k < robots; ++k) {
    const double side = k % 2 == 1 ? 1.0 : -1.0;  // left, right, left, ...
    const int pair = (k + 1) / 2;                  // 1, 1, 2, 2, ...
    switch (shape) {
      case QuickShape::kLine: o.emplace_back(0.0, side * pair * spacing); break;
      case QuickShape::kColumn: o.emplace_back(-k * spacing, 0.0); break;
      case QuickShape::kDiamond: {
        // Rows behind the leader of two, one, two, ...: (-s, +-s), (-2s, 0), (-3s, +-s), ...
        const int row = (k + 2) / 3 * 2 - (k % 3 == 0 ? 0 : 1);  // 1, 1, 2, 3, 3, 4, ...
        if (row % 2 == 0) {
          o.emplace_back(-row * spacing, 0.0);
        } else {
          o.emplace_back(-row * spacing, (k % 3 == 1 ? 1.0 : -1.0) * spacing);
        }
        break;
      }
      case QuickShape::kWedge: o.emplace_back(-pair * spacing, side * pair * spacing); break;
      case QuickShape::kTriangle: {
        // Row r (1, 2, ...) holds r + 1 robots, centred behind the leader.
        int row = 1, first = 1;
        while (k >= first + row + 1) first += ++row;
        const int slot = k - first;
        o.emplace_back(-row * spacing, (0.5 * row - slot) * spacing);
        break;
      }
    }
  }
  return o;
}

}  // namespace

std::string quick_formation_yaml(QuickShape shape, int robots, double spacing_m) {
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "formation:\n  robots: [leader";
  for (int k = 1; k < robots; ++k) yaml << ", follower" << k;
  yaml << "]\n  leader: leader\n  shape:\n";
  const std::vector<Eigen::Vector2d> o = offsets(shape, std::max(robots, 1), spacing_m);
  for (int k = 0; k < robots; ++k) {
    yaml << "    " << (k == 0 ? std::string("leader") : "follower" + std::to_string(k)) << ": [" << o[k].x() << ", "
         << o[k].y() << "]\n";
  }
  yaml << "  links:\n";
  for (int k = 1; k < robots; ++k) {
    const std::string name = "follower" + std::to_string(k);
    yaml << "    - {robots: [leader, " << name << "], kind: both}\n";
    if (k > 1) yaml << "    - {robots: [" << (k == 2 ? "follower1" : "follower" + std::to_string(k - 1)) << ", " << name
                    << "], kind: linear}\n";
  }
  return yaml.str();
}

formation::FormationConfig quick_formation(QuickShape shape, int robots, double spacing_m) {
  // One validation path: the generated config is parsed like a file.
  return formation::parse_formation_config(quick_formation_yaml(shape, robots, spacing_m), "<quick mode formation>");
}

Scenario quick_scenario(const std::string& map_yaml, const Eigen::Vector3d& start, const Eigen::Vector2d& goal,
                        QuickShape shape, int robots, double spacing_m) {
  Scenario s;
  s.source = std::filesystem::absolute(map_yaml).lexically_normal().string();
  s.name = "quick-" + std::filesystem::path(map_yaml).stem().string();
  s.world_map = formation::load_map_server_yaml(map_yaml);
  s.leader_map = s.world_map;
  s.formation = quick_formation(shape, robots, spacing_m);
  s.T_world_leader_start = formation::Pose2{{start.x(), start.y()}, formation::deg_to_rad(start.z())};
  s.goal_world_m = goal;
  check_scenario_geometry(s);
  // The budget follows the map: the leader's own first plan, at a formation's pace.
  s.duration_s = std::ceil(time_budget(s.leader_map, s.formation.planner, s.formation.robot.footprint,
                                       s.T_world_leader_start.translation_m, s.goal_world_m)
                               .duration_s);
  return s;
}

}  // namespace harness
