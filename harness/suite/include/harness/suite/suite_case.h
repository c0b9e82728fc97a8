#pragma once

#include <cstdint>
#include <string>

#include "harness/scenario/quick_scenario.h"
#include "harness/scenario/scenario.h"
#include "harness/suite/procedural_map.h"

namespace harness {

/// One case of the generated suite: a map nobody here drew, a formation as a user would
/// write it, a start and a goal far apart, and a time budget from the leader's E* path.
struct SuiteCase {
  std::size_t index = 0;
  MapKind map_kind = MapKind::kCave;
  std::string map_description;
  QuickShape shape = QuickShape::kTriangle;
  int robots = 3;
  double spacing_m = 1.0;
  /// The leader starts facing away from the goal (a quarter of the cases off corridors).
  bool facing_away = false;
  /// The leader's start heading as the scenario file writes it [deg].
  double start_heading_deg = 0.0;
  int people = 0;
  /// The formation config file, as a user would write it (quick_formation_yaml).
  std::string formation_yaml;
  /// The run: map, formation, start, goal, people, seed and budget; every model the
  /// harness's default.
  Scenario scenario;
};

/// Stable name of a shape ("line", "column", "wedge", "triangle", "diamond").
const char* to_string(QuickShape shape);

/// Draws case `index` of the suite of `suite_seed`: the same two numbers give the same case
/// on every machine. Every robot starts with free ground 5 cm beyond its corners' circle,
/// room to turn on the spot (its forward laser has not seen what is behind it). Kinds of map, shapes (line, column, wedge, triangle, diamond), robot
/// counts (2 to 8) and spacings (0.8 to 2.5 m) are drawn uniformly; a draw whose formation
/// does not fit at the start is drawn again from the same generator, the formation too
/// after ten tries (so the suite under-represents formations wider than its maps allow).
SuiteCase draw_suite_case(std::uint64_t suite_seed, std::size_t index);

/// Writes the case's files into `dir` (created): map.pgm and map.yaml (map_server form),
/// formation.yaml and scenario.yaml, so `formation-harness run DIR/scenario.yaml` replays
/// the case. Throws std::runtime_error when a file cannot be written.
void write_suite_case(const SuiteCase& suite_case, const std::string& dir);

}  // namespace harness
