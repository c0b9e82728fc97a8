#pragma once

namespace formation {

/// Gains of the virtual spring-damper structure (paper, eq. 2-4), and its force bound.
///
/// The defaults were chosen with the motion generator defaults (MotionModelParameters) so
/// that one follower tied to a leader by one linear link is slightly overdamped, as the
/// paper asks: the closed loop m e'' + (c_body + kv) e' + ks e = 0, with
/// c_body = 2b/r + fd, has damping ratio (c_body + kv) / (2 sqrt(ks m)) ~= 1.05 for
/// m = 12 kg (tests/unit/structure/overdamped_link_test.cpp pins it).
struct StructureGains {
  /// ks of eq. 2: force per metre of stretch of a linear link [N/m].
  double spring_stiffness_N_per_m = 30.0;
  /// kv of eq. 2: force per m/s of relative velocity along a linear link [N s/m].
  double link_damping_Ns_per_m = 26.0;
  /// kro of eq. 3: torsional stiffness; the force is kro * dtheta / d [N m/rad].
  double torsional_stiffness_Nm_per_rad = 20.0;
  /// fd of eq. 4: damping of the robot's own velocity [N s/m].
  double body_damping_Ns_per_m = 2.0;
  /// Bound on the force of any one link, linear or torsional [N], > 0. The paper bounds
  /// every force; bounding each link matters most: a link grows linearly with its
  /// deformation, a wall only as 1/d^2, so without it a formation squeezed through a
  /// passage narrower than itself is held out of it by its own links.
  double max_link_force_N = 10.0;
};

}  // namespace formation
