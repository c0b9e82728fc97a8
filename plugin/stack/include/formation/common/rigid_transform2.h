#pragma once

#include <Eigen/Core>

namespace formation {

/// T_A_B as a rotation matrix R_A_B and a translation (the origin of B in A, m): the one
/// place a plane transform's arithmetic is written. Pose2's own methods go through it;
/// a loop that maps many points with one pose keeps Pose2::rigid_transform(), evaluated
/// once, and so gets the same bits without a sine and a cosine per point.
class RigidTransform2 {
 public:
  RigidTransform2(const Eigen::Matrix2d& R_A_B, const Eigen::Vector2d& translation_m)
      : R_A_B_(R_A_B), translation_m_(translation_m) {}

  /// Maps a point p_B (in B) to p_A [m].
  Eigen::Vector2d transform_point(const Eigen::Vector2d& p_B) const { return translation_m_ + R_A_B_ * p_B; }
  /// Maps a point p_A (in A) to p_B [m].
  Eigen::Vector2d inverse_transform_point(const Eigen::Vector2d& p_A) const {
    return R_A_B_.transpose() * (p_A - translation_m_);
  }
  /// Rotates a free vector from B to A; units unchanged.
  Eigen::Vector2d rotate_to_parent(const Eigen::Vector2d& v_B) const { return R_A_B_ * v_B; }
  /// Rotates a free vector from A to B; units unchanged.
  Eigen::Vector2d rotate_to_child(const Eigen::Vector2d& v_A) const { return R_A_B_.transpose() * v_A; }

 private:
  Eigen::Matrix2d R_A_B_;
  Eigen::Vector2d translation_m_;
};

}  // namespace formation
