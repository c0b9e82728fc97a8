#include "harness/suite/suite_case.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "formation/common/angle.h"
#include "formation/config/config_error.h"
#include "harness/scenario/load_scenario.h"
#include "harness/scenario/time_budget.h"
#include "harness/sim/seeded_random.h"

namespace harness {
namespace {

constexpr QuickShape kShapes[] = {QuickShape::kLine, QuickShape::kColumn, QuickShape::kWedge, QuickShape::kTriangle,
                                  QuickShape::kDiamond};
// The generator of the suite's cases, apart from every run's components.
constexpr std::uint64_t kSuiteComponent = 0x5157'0000'0000'0000ull;

// The run's seed: distinct for every case of every suite seed.
std::uint64_t run_seed(std::uint64_t suite_seed, std::size_t index) { return suite_seed * 100003ull + index + 1; }

// Free ground beyond each robot's corners' circle at the start [m].
constexpr double kStartRoom_m = 0.05;

// Whether every cell within `radius_m` of `centre_world_m` is on the map and free.
bool disc_is_free(const formation::OccupancyMap& map, const Eigen::Vector2d& centre_world_m, double radius_m) {
  const double step = map.geometry.resolution_m;
  for (double dx = -radius_m; dx <= radius_m; dx += step) {
    for (double dy = -radius_m; dy <= radius_m; dy += step) {
      if (dx * dx + dy * dy > radius_m * radius_m) continue;
      const formation::CellIndex c = map.geometry.cell_of(centre_world_m + Eigen::Vector2d(dx, dy));
      if (!map.geometry.contains(c) || map.at(c) != formation::CellOccupancy::kFree) return false;
    }
  }
  return true;
}

double uniform(double low, double high, std::mt19937_64* g) { return std::uniform_real_distribution<double>(low, high)(*g); }

// Rounded to the centimetre, as a user would write it.
double centimetres(double v) { return std::round(100.0 * v) / 100.0; }

std::string number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

const char* to_string(QuickShape shape) {
  switch (shape) {
    case QuickShape::kLine: return "line";
    case QuickShape::kColumn: return "column";
    case QuickShape::kWedge: return "wedge";
    case QuickShape::kTriangle: return "triangle";
    case QuickShape::kDiamond: return "diamond";
  }
  return "unknown";
}

SuiteCase draw_suite_case(std::uint64_t suite_seed, std::size_t index) {
  std::mt19937_64 g = component_generator(suite_seed, kSuiteComponent + index);
  SuiteCase c;
  c.index = index;
  c.map_kind = kMapKinds[std::uniform_int_distribution<int>(0, 3)(g)];
  std::optional<formation::FormationConfig> drawn_config;  // parsed once per formation drawn
  for (int attempt = 0; attempt < 200; ++attempt) {
    // A new formation every ten draws: one too wide for the kind of map never fits.
    if (attempt % 10 == 0) {
      c.shape = kShapes[std::uniform_int_distribution<int>(0, 4)(g)];
      c.robots = std::uniform_int_distribution<int>(2, 8)(g);
      c.spacing_m = centimetres(uniform(0.8, 2.5, &g));
      drawn_config.reset();
    }
    if (!drawn_config) {
      try {
        drawn_config = quick_formation(c.shape, c.robots, c.spacing_m);
      } catch (const formation::ConfigError&) {
        c.spacing_m = centimetres(uniform(0.8, 2.5, &g));  // robots on each other: another spacing
        continue;
      }
    }
    const formation::FormationConfig& config = *drawn_config;
    // The start as a scenario file writes it: centimetres and hundredths of a degree.
    c.facing_away = c.map_kind != MapKind::kCorridors && uniform(0.0, 1.0, &g) < 0.25;
    const auto start_pose = [&](const Eigen::Vector2d& p, double heading_rad, double* heading_deg) {
      *heading_deg = centimetres(formation::rad_to_deg(heading_rad));
      if (c.facing_away) *heading_deg += *heading_deg > 0.0 ? -180.0 : 180.0;
      return formation::Pose2{{centimetres(p.x()), centimetres(p.y())}, formation::deg_to_rad(*heading_deg)};
    };
    Scenario& s = c.scenario;
    s = Scenario{};
    s.name = "suite-" + std::to_string(index);
    s.formation = config;
    s.seed = run_seed(suite_seed, index);
    const StartFits fits = [&](const formation::OccupancyMap& map, const Eigen::Vector2d& p, double heading_rad) {
      Scenario probe;
      probe.world_map = map;
      probe.formation = config;
      double heading_deg = 0.0;
      probe.T_world_leader_start = start_pose(p, heading_rad, &heading_deg);
      probe.goal_world_m = probe.T_world_leader_start.translation_m;
      try {
        check_scenario_geometry(probe);
      } catch (const formation::ConfigError&) {
        return false;  // a robot of the formation in a wall, or off the map
      }
      // Room to turn on the spot: a forward laser has not seen what is behind a robot at
      // the start, and the governor cannot keep a corner off a wall it never saw.
      const double turn_radius_m = config.robot.footprint.circumradius_m() + kStartRoom_m;
      for (const Eigen::Vector2d& offset : config.shape_offsets_leader_m) {
        if (!disc_is_free(map, probe.T_world_leader_start.transform_point(offset), turn_radius_m)) return false;
      }
      return true;
    };
    ProceduralMap drawn;
    try {
      drawn = draw_map(c.map_kind, config.robot.footprint.inscribed_radius_m() + 0.05, 12.0, fits, &g);
    } catch (const std::runtime_error&) {
      continue;
    }
    s.world_map = drawn.map;
    s.leader_map = drawn.map;
    s.T_world_leader_start = start_pose(drawn.start_world_m, drawn.start_heading_rad, &c.start_heading_deg);
    s.goal_world_m = {centimetres(drawn.goal_world_m.x()), centimetres(drawn.goal_world_m.y())};
    check_scenario_geometry(s);  // the goal too
    // People in a third of the cases, walking back and forth across the ground.
    c.people = uniform(0.0, 1.0, &g) < 1.0 / 3.0 ? std::uniform_int_distribution<int>(1, 3)(g) : 0;
    for (int k = 0; k < c.people; ++k) {
      WalkingPerson person;
      const Eigen::Vector2d from = s.T_world_leader_start.translation_m + (s.goal_world_m - s.T_world_leader_start.translation_m) * uniform(0.3, 0.7, &g);
      const double across = uniform(-M_PI, M_PI, &g);
      const Eigen::Vector2d step = uniform(1.5, 4.0, &g) * Eigen::Vector2d(std::cos(across), std::sin(across));
      person.waypoints_world_m = {{centimetres((from - step).x()), centimetres((from - step).y())},
                                  {centimetres((from + step).x()), centimetres((from + step).y())}};
      person.speed_mps = centimetres(uniform(0.4, 1.2, &g));
      person.start_time_s = centimetres(uniform(0.0, 30.0, &g));
      person.back_and_forth = true;
      s.people.push_back(person);
    }
    s.duration_s = std::ceil(time_budget(s.leader_map, s.formation.planner, s.formation.robot.footprint,
                                         s.T_world_leader_start.translation_m, s.goal_world_m)
                                 .duration_s);
    c.map_description = drawn.description;
    c.formation_yaml = quick_formation_yaml(c.shape, c.robots, c.spacing_m);
    return c;
  }
  throw std::runtime_error("suite case " + std::to_string(index) + ": no formation fitted at a start in 200 draws");
}

void write_suite_case(const SuiteCase& c, const std::string& dir_text) {
  namespace fs = std::filesystem;
  const fs::path dir(dir_text);
  fs::create_directories(dir);
  const formation::OccupancyMap& map = c.scenario.world_map;
  {
    std::ofstream pgm(dir / "map.pgm", std::ios::binary);
    pgm << "P5\n" << map.geometry.width << " " << map.geometry.height << "\n255\n";
    for (int y = map.geometry.height - 1; y >= 0; --y) {  // image rows from the top
      for (int x = 0; x < map.geometry.width; ++x) {
        pgm.put(static_cast<char>(map.at({x, y}) == formation::CellOccupancy::kOccupied ? 0 : 254));
      }
    }
    if (!pgm) throw std::runtime_error("cannot write " + (dir / "map.pgm").string());
  }
  std::ofstream(dir / "map.yaml") << "# A suite case's map (formation-harness suite).\nimage: map.pgm\nresolution: "
                                  << number(map.geometry.resolution_m) << "\norigin: [" << number(map.geometry.origin_world_m.x())
                                  << ", " << number(map.geometry.origin_world_m.y())
                                  << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(dir / "formation.yaml") << "# A suite case's formation: " << to_string(c.shape) << " of " << c.robots
                                        << ", " << c.spacing_m << " m apart.\n"
                                        << c.formation_yaml;
  const Scenario& s = c.scenario;
  std::ofstream scenario(dir / "scenario.yaml");
  scenario << "# Suite case " << c.index << ": " << c.map_description << "; " << to_string(c.shape) << " of " << c.robots
           << " robots " << c.spacing_m << " m apart" << (c.facing_away ? ", starting away from the goal" : "") << ".\n"
           << "name: " << s.name << "\nmap: {yaml: map.yaml}\nformation: formation.yaml\n"
           << "start: {x_m: " << number(s.T_world_leader_start.translation_m.x()) << ", y_m: "
           << number(s.T_world_leader_start.translation_m.y())
           << ", heading_deg: " << number(c.start_heading_deg) << "}\n"
           << "goal: [" << number(s.goal_world_m.x()) << ", " << number(s.goal_world_m.y()) << "]\n"
           << "seed: " << s.seed << "\nduration_s: " << number(s.duration_s) << "\n";
  if (!s.people.empty()) {
    scenario << "people:\n";
    for (const WalkingPerson& p : s.people) {
      scenario << "  - {path: [";
      for (std::size_t k = 0; k < p.waypoints_world_m.size(); ++k) {
        scenario << (k ? ", " : "") << "[" << number(p.waypoints_world_m[k].x()) << ", " << number(p.waypoints_world_m[k].y())
                 << "]";
      }
      scenario << "], speed_mps: " << number(p.speed_mps) << ", start_s: " << number(p.start_time_s)
               << ", back_and_forth: true}\n";
    }
  }
  if (!scenario) throw std::runtime_error("cannot write " + (dir / "scenario.yaml").string());
}

}  // namespace harness
