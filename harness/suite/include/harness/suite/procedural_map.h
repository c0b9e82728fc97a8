#pragma once

#include <functional>
#include <random>
#include <string>

#include "formation/maps/occupancy_map.h"

namespace harness {

/// The kinds of map the generated suite draws: none of them is one of the paper's.
enum class MapKind {
  kCave,         ///< cellular-automaton caves of 24 to 32 m
  kOffice,       ///< rooms off a hallway, doors 0.8 to 1.5 m wide, some between rooms
  kCorridors,    ///< a corridor 1.6 to 3.5 m wide turning by right angles and 135 degrees
  kOpenGround,   ///< a walled field with boxes and posts scattered over it
};
inline constexpr MapKind kMapKinds[] = {MapKind::kCave, MapKind::kOffice, MapKind::kCorridors, MapKind::kOpenGround};

/// Stable name of a kind ("cave", "office", "corridors", "open_ground").
const char* to_string(MapKind kind);

/// A drawn map: its cells at 0.05 m, where a run may start and end, and a line that
/// describes it.
struct ProceduralMap {
  MapKind kind = MapKind::kCave;
  formation::OccupancyMap map;
  /// Where a formation may start and where its goal is, world [m]: far apart, and joined
  /// by free ground a Pioneer's footprint fits through. For corridors, the heading along
  /// the first leg; elsewhere towards the goal.
  Eigen::Vector2d start_world_m = Eigen::Vector2d::Zero();
  double start_heading_rad = 0.0;
  Eigen::Vector2d goal_world_m = Eigen::Vector2d::Zero();
  std::string description;
};

/// Whether a formation fits at a start on a drawn map (world [m], heading [rad]).
using StartFits = std::function<bool(const formation::OccupancyMap& map, const Eigen::Vector2d& start_world_m,
                                     double heading_rad)>;

/// Draws a map of `kind` from `generator`, deterministic in its state, with a start where
/// `fits` and a goal at least `min_separation_m` [m] from it, both in the part of the free
/// ground a disc of `passage_radius_m` [m] reaches from either. Throws std::runtime_error
/// when no start of 30 tried fits, or no goal is far enough (the caller draws again).
ProceduralMap draw_map(MapKind kind, double passage_radius_m, double min_separation_m, const StartFits& fits,
                       std::mt19937_64* generator);

}  // namespace harness
