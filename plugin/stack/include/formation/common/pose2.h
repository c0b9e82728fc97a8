#pragma once

#include <Eigen/Core>
#include <cmath>

#include "formation/common/rigid_transform2.h"

namespace formation {

/// A rigid transform in the plane: the pose of frame B expressed in frame A,
/// written T_A_B in names (T_world_robot, T_robot_sensor).
///
/// translation_m is the origin of B in A [m]; heading_rad is the angle from A's
/// x axis to B's x axis, counter-clockwise positive [rad].
struct Pose2 {
  Eigen::Vector2d translation_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;

  /// Rotation matrix R_A_B.
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(heading_rad);
    const double s = std::sin(heading_rad);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }

  /// Unit vector of B's x axis, expressed in A.
  Eigen::Vector2d x_axis() const { return {std::cos(heading_rad), std::sin(heading_rad)}; }

  /// The transform as a matrix and a translation, to map many points with one rotation.
  RigidTransform2 rigid_transform() const { return RigidTransform2(rotation(), translation_m); }

  /// Maps a point p_B (in B) to p_A [m].
  Eigen::Vector2d transform_point(const Eigen::Vector2d& p_B) const { return rigid_transform().transform_point(p_B); }

  /// Maps a point p_A (in A) to p_B [m].
  Eigen::Vector2d inverse_transform_point(const Eigen::Vector2d& p_A) const {
    return rigid_transform().inverse_transform_point(p_A);
  }

  /// Rotates a free vector (velocity, force) from B to A; units unchanged.
  Eigen::Vector2d rotate_to_parent(const Eigen::Vector2d& v_B) const { return rigid_transform().rotate_to_parent(v_B); }

  /// Rotates a free vector from A to B; units unchanged.
  Eigen::Vector2d rotate_to_child(const Eigen::Vector2d& v_A) const { return rigid_transform().rotate_to_child(v_A); }

  /// T_A_C = T_A_B * T_B_C.
  Pose2 compose(const Pose2& T_B_C) const {
    return Pose2{transform_point(T_B_C.translation_m), heading_rad + T_B_C.heading_rad};
  }

  bool is_finite() const { return translation_m.allFinite() && std::isfinite(heading_rad); }
};

}  // namespace formation
