#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formation/common/robot_state.h"

namespace formation {

/// A linear spring-damper link between robots a and b (an element a_ab = 1 of the
/// paper's selection matrix A, eq. 1).
struct LinearLink {
  RobotIndex a = 0;
  RobotIndex b = 0;
  /// Rest distance d0_ab between the two robot centres [m], > 0.
  double rest_distance_m = 1.0;
};

/// A torsional spring link between robots a and b (an element b_ab = 1 of matrix B).
struct TorsionalLink {
  RobotIndex a = 0;
  RobotIndex b = 0;
  /// Rest angle theta0_ab: direction of the vector from a to b, measured in the
  /// formation's reference frame (see AngleReference), counter-clockwise positive [rad].
  double rest_angle_rad = 0.0;
};

/// Frame in which the link angles theta_ab of eq. 3 are measured.
///
/// Open point of the paper, decided here: kLeaderHeading (the default) measures theta_ab
/// from the leader's heading, so the rest shape turns with the leader as the formation
/// follows its path, and shapes given as offsets in the leader's frame map directly to
/// rest angles. Under it the torsional links act on the followers only: the leader turns
/// the reference frame itself, and is not held back by it. kWorld measures from the world
/// x axis, for formations that must keep a fixed orientation in the world whatever the
/// leader does; there the torsional links act on both ends.
enum class AngleReference { kLeaderHeading, kWorld };

/// The virtual structure: robots, the leader, and the links of matrices A and B.
/// Built and validated by the config loader; code past it trusts these invariants:
/// at least two robots, unique names, leader < size, every link joins two distinct
/// existing robots, no duplicate link of one kind, rest distances > 0.
struct FormationSpec {
  std::vector<std::string> robot_names;
  RobotIndex leader = 0;
  std::vector<LinearLink> linear_links;
  std::vector<TorsionalLink> torsional_links;
  AngleReference angle_reference = AngleReference::kLeaderHeading;

  std::size_t robot_count() const { return robot_names.size(); }

  /// Index of the robot called `name`, if there is one.
  std::optional<RobotIndex> find_robot(const std::string& name) const;

  /// True when robot `robot` is an endpoint of at least one link with `other`.
  bool linked(RobotIndex robot, RobotIndex other) const;
};

/// Rest distance between robots a and b of a shape given as robot offsets in the
/// leader's frame (x forward, y left) [m].
double rest_distance_from_shape(const std::vector<Eigen::Vector2d>& offsets_leader_m, RobotIndex a,
                                RobotIndex b);

/// Rest angle of the vector from a to b for a shape given in the leader's frame [rad]:
/// the angle in the leader frame, which is the rest angle for AngleReference::kLeaderHeading.
double rest_angle_from_shape(const std::vector<Eigen::Vector2d>& offsets_leader_m, RobotIndex a,
                             RobotIndex b);

}  // namespace formation
