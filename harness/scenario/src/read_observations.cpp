#include "read_observations.h"

#include <cmath>
#include <sstream>

namespace harness {
namespace {

using namespace formation::yaml_reader;

Zone read_zone(const Context& ctx, const YAML::Node& node, const std::string& key, const formation::OccupancyMap& map) {
  MapReader z(ctx, node, key);
  Zone zone;
  if (!z.has("name")) ctx.fail(node, z.key_path("name"), "missing");
  zone.name = read_string(ctx, z.child("name"), z.key_path("name"));
  const YAML::Node corners = z.child("polygon");
  if (!corners.IsSequence() || corners.size() < 3) {
    ctx.fail(corners.IsDefined() ? corners : node, z.key_path("polygon"),
             "expected a list of at least three [x, y] corners in metres, got " + describe(corners));
  }
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::string corner_key = z.key_path("polygon[" + std::to_string(k) + "]");
    const Eigen::Vector2d corner = read_point(ctx, corners[k], corner_key);
    if (!map.geometry.contains_point(corner)) {
      std::ostringstream where;
      where << "lies outside the map, at (" << corner.x() << ", " << corner.y() << ")";
      ctx.fail(corners[k], corner_key, where.str());
    }
    zone.polygon_world_m.push_back(corner);
  }
  double twice_area = 0.0;
  for (std::size_t k = 0, j = zone.polygon_world_m.size() - 1; k < zone.polygon_world_m.size(); j = k++) {
    const Eigen::Vector2d& a = zone.polygon_world_m[j];
    const Eigen::Vector2d& b = zone.polygon_world_m[k];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (std::abs(twice_area) < 1e-9) ctx.fail(corners, z.key_path("polygon"), "encloses no area");
  z.finish();
  return zone;
}

}  // namespace

ObservationSpec read_observations(const Context& ctx, const YAML::Node& node, const formation::OccupancyMap& map) {
  MapReader r(ctx, node, "observations");
  ObservationSpec spec;
  spec.shape_tolerance_fraction =
      r.real("shape_tolerance_fraction", spec.shape_tolerance_fraction, between(0.0, 1.0));
  spec.control_budget_s = r.real("control_budget_ms", 1000.0 * spec.control_budget_s, positive()) / 1000.0;
  const YAML::Node narrow = r.child("narrow_zones");
  if (narrow.IsDefined()) {
    if (!narrow.IsSequence() || narrow.size() == 0) {
      ctx.fail(narrow, "observations.narrow_zones", "expected a non-empty list of zones, got " + describe(narrow));
    }
    for (std::size_t k = 0; k < narrow.size(); ++k) {
      spec.narrow_zones.push_back(read_zone(ctx, narrow[k], "observations.narrow_zones[" + std::to_string(k) + "]", map));
    }
  }
  if (r.has("max_turn_reversals_per_min")) {
    spec.max_turn_reversals_per_min = r.real("max_turn_reversals_per_min", 0.0, positive());
  }
  if (r.has("blocked_street")) {
    spec.blocked_street = read_zone(ctx, r.child("blocked_street"), "observations.blocked_street", map);
  }
  if (r.has("single_file_zone")) {
    spec.single_file_zone = read_zone(ctx, r.child("single_file_zone"), "observations.single_file_zone", map);
  }
  if (r.has("min_still_cycles_at_start")) {
    spec.min_still_cycles_at_start = static_cast<std::size_t>(r.integer("min_still_cycles_at_start", 0, 1));
  }
  if (r.has("max_velocity_tracking_fraction")) {
    spec.max_velocity_tracking_fraction = r.real("max_velocity_tracking_fraction", 0.0, between(0.0, 1.0));
  }
  r.finish();
  return spec;
}

}  // namespace harness
