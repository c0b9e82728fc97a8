#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace harness {

/// A named place of a map: a simple polygon, corners in the world frame [m], in order.
struct Zone {
  std::string name;
  std::vector<Eigen::Vector2d> polygon_world_m;  ///< at least three corners

  /// True when `point_world_m` [m] lies inside the polygon (even-odd rule).
  bool contains(const Eigen::Vector2d& point_world_m) const;
};

/// The paper's observations a scenario asks to be checked (the scenario file's
/// `observations:` block; docs/paper-reproduction.md). Every check is optional; the
/// always-on ones (collision-free, goal reached, compute time of a control cycle against
/// the budget) need no key. Thresholds are the paper's or documented beside the key.
struct ObservationSpec {
  /// A formation is "in its shape" when its formation error is below this fraction of its
  /// smallest linear-link rest distance (the paper: 10 %).
  double shape_tolerance_fraction = 0.10;
  /// The paper's budget for one control cycle's computation [s].
  double control_budget_s = 0.3;
  /// Places narrower than the formation: the formation must deform inside them (error above
  /// the tolerance while the leader is inside) and take its shape back after the last one
  /// and keep it to the end of the run.
  std::vector<Zone> narrow_zones;
  /// Smooth motion: at most this many reversals of each robot's turning direction per
  /// minute of motion (docs/paper-reproduction.md defines the count).
  std::optional<double> max_turn_reversals_per_min;
  /// A street that is blocked in the world but open in the leader's map: at least one
  /// replan must take the leader's global path off it.
  std::optional<Zone> blocked_street;
  /// A zone where only one robot fits: robots pass it one at a time, the follower
  /// entering second slows down while the first is inside, and the slow-down reaches the
  /// leader; angular perturbations concentrate while robots are in it.
  std::optional<Zone> single_file_zone;
  /// The followers must stay still for more than this many control cycles at the start
  /// while their spring forces grow (the dead band holds them).
  std::optional<std::size_t> min_still_cycles_at_start;
  /// Commanded and actual velocities stay close: the RMS of their difference over the run,
  /// as a fraction of the robot's forward-speed and turn-rate limits, at most this.
  std::optional<double> max_velocity_tracking_fraction;
};

}  // namespace harness
