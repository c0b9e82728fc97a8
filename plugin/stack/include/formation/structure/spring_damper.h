#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formation/structure/formation_spec.h"
#include "formation/structure/structure_gains.h"

namespace formation {

/// Position and velocity of a robot centre in world, as the structure sees it.
struct LinkEndpoint {
  Eigen::Vector2d p_world_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_world_mps = Eigen::Vector2d::Zero();
};

/// Below this centre distance a link has no usable direction [m]; see the functions.
inline constexpr double kDegenerateLinkLength_m = 1e-6;

/// Force on robot `self` from a linear spring-damper link to `other` (paper, eq. 2),
/// in world [N]:
///
///   sd = ks (d - d0) du + kv ((v_other - v_self) . du) du
///
/// du is the unit vector from self to other, so a stretched link (d > d0) pulls self
/// towards other. Open point decided here: v_ij of eq. 2 is the relative velocity of other
/// with respect to self projected on du, so the damper only resists the link's rate of
/// extension, it never drags robots sideways, and the force on other is exactly the
/// opposite of the force on self. Robots closer than kDegenerateLinkLength_m give zero.
Eigen::Vector2d linear_link_force_world(const LinkEndpoint& self, const LinkEndpoint& other,
                                        double rest_distance_m, const StructureGains& gains);

/// Force on robot `self` from a torsional spring link to `other` (paper, eq. 3), in
/// world [N]:
///
///   st = kro * wrap(theta - theta0) / d * n
///
/// theta is the direction of the vector from self to other, measured from
/// `reference_heading_rad` (world angle of the formation's reference direction: the
/// leader's heading, or 0 for AngleReference::kWorld). Open point decided here: n is du
/// (self to other) rotated +90 degrees. With that n the sign of eq. 3 restores: when other
/// sits counter-clockwise of its rest direction, self is pushed along +n and other along
/// -n, both turning the link back, and the two forces cancel (no net force on the team).
/// The magnitude is kro |dtheta| / d, with d clamped below at kMinTorsionalLength_m so a
/// collapsed link stays bounded before the total is saturated.
Eigen::Vector2d torsional_link_force_world(const LinkEndpoint& self, const LinkEndpoint& other,
                                           double rest_angle_rad, double reference_heading_rad,
                                           const StructureGains& gains);

/// Shortest link length used in the torsional term's 1/d [m].
inline constexpr double kMinTorsionalLength_m = 0.05;

/// Damping force of the robot's own velocity (paper, eq. 4), in world [N].
///
/// Open point decided here: eq. 4 writes D = fd v; a damping force opposes the motion, so
/// we read it as D = -fd v with fd >= 0 (StructureGains::body_damping_Ns_per_m).
Eigen::Vector2d body_damping_force_world(const Eigen::Vector2d& v_world_mps,
                                         const StructureGains& gains);

/// The contribution of one link to SD_self, for diagnostics.
struct LinkForce {
  enum class Kind { kLinear, kTorsional };
  Kind kind = Kind::kLinear;
  /// Index into FormationSpec::linear_links or torsional_links, by kind.
  std::size_t link_index = 0;
  RobotIndex other = 0;
  /// The link's force after saturation at StructureGains::max_link_force_N.
  Eigen::Vector2d force_world_N = Eigen::Vector2d::Zero();
  bool saturated = false;
  /// A linear link that saw its other end along a detour (LinkDetour), not straight.
  bool detoured = false;
};

/// SD_self of eq. 1, in world [N], and the term of every link it summed.
struct StructureForce {
  Eigen::Vector2d total_world_N = Eigen::Vector2d::Zero();
  std::vector<LinkForce> links;
};

/// Computes SD_self (eq. 1) over every link of `spec` that has `self` as an endpoint, each
/// link's force saturated at gains.max_link_force_N (the same bound seen from both ends, so
/// each link still pushes its two robots equally and oppositely).
///
/// `endpoints[k]` is robot k's position and velocity, or nullopt when no usable state of
/// robot k is available: links to such robots are skipped (the controller decides before
/// calling whether that is acceptable). endpoints[self] must be set.
/// `reference_heading_rad` is as in torsional_link_force_world; nullopt when the reference
/// direction is unknown (the leader's state is stale), which skips every torsional link.
/// `out` is overwritten; its storage is reused across calls.
void compute_structure_force(const FormationSpec& spec, const StructureGains& gains, RobotIndex self,
                             const std::vector<std::optional<LinkEndpoint>>& endpoints,
                             std::optional<double> reference_heading_rad, StructureForce* out);

/// The same, with the linear links seeing `linear_endpoints` (a detour's, LinkDetour) and
/// the torsional links `endpoints`; `detoured[k]` marks robot k's linear links as detoured.
void compute_structure_force(const FormationSpec& spec, const StructureGains& gains, RobotIndex self,
                             const std::vector<std::optional<LinkEndpoint>>& endpoints,
                             const std::vector<std::optional<LinkEndpoint>>& linear_endpoints,
                             const std::vector<bool>& detoured, std::optional<double> reference_heading_rad,
                             StructureForce* out);

}  // namespace formation
