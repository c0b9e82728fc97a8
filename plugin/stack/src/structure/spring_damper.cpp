#include "formation/structure/spring_damper.h"

#include <algorithm>
#include <cmath>

#include "formation/common/angle.h"
#include "formation/common/saturation.h"

namespace formation {

Eigen::Vector2d linear_link_force_world(const LinkEndpoint& self, const LinkEndpoint& other,
                                        double rest_distance_m, const StructureGains& gains) {
  const Eigen::Vector2d self_to_other = other.p_world_m - self.p_world_m;
  const double distance_m = self_to_other.norm();
  if (distance_m < kDegenerateLinkLength_m) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d du = self_to_other / distance_m;
  const double extension_rate_mps = (other.v_world_mps - self.v_world_mps).dot(du);
  return (gains.spring_stiffness_N_per_m * (distance_m - rest_distance_m) +
          gains.link_damping_Ns_per_m * extension_rate_mps) *
         du;
}

Eigen::Vector2d torsional_link_force_world(const LinkEndpoint& self, const LinkEndpoint& other,
                                           double rest_angle_rad, double reference_heading_rad,
                                           const StructureGains& gains) {
  const Eigen::Vector2d self_to_other = other.p_world_m - self.p_world_m;
  const double distance_m = self_to_other.norm();
  if (distance_m < kDegenerateLinkLength_m) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d du = self_to_other / distance_m;
  const Eigen::Vector2d n(-du.y(), du.x());
  const double angle_rad = std::atan2(du.y(), du.x()) - reference_heading_rad;
  const double angle_error_rad = wrap_angle(angle_rad - rest_angle_rad);
  return gains.torsional_stiffness_Nm_per_rad * angle_error_rad /
         std::max(distance_m, kMinTorsionalLength_m) * n;
}

Eigen::Vector2d body_damping_force_world(const Eigen::Vector2d& v_world_mps,
                                         const StructureGains& gains) {
  return -gains.body_damping_Ns_per_m * v_world_mps;
}

void compute_structure_force(const FormationSpec& spec, const StructureGains& gains, RobotIndex self,
                             const std::vector<std::optional<LinkEndpoint>>& endpoints,
                             std::optional<double> reference_heading_rad, StructureForce* out) {
  compute_structure_force(spec, gains, self, endpoints, endpoints, std::vector<bool>(endpoints.size(), false),
                          reference_heading_rad, out);
}

void compute_structure_force(const FormationSpec& spec, const StructureGains& gains, RobotIndex self,
                             const std::vector<std::optional<LinkEndpoint>>& endpoints,
                             const std::vector<std::optional<LinkEndpoint>>& linear_endpoints,
                             const std::vector<bool>& detoured, std::optional<double> reference_heading_rad,
                             StructureForce* out) {
  out->total_world_N.setZero();
  out->links.clear();
  const LinkEndpoint& me = *endpoints[self];
  const auto other_end = [&](RobotIndex a, RobotIndex b) -> std::optional<RobotIndex> {
    if (a == self) return b;
    if (b == self) return a;
    return std::nullopt;
  };

  for (std::size_t k = 0; k < spec.linear_links.size(); ++k) {
    const LinearLink& link = spec.linear_links[k];
    const std::optional<RobotIndex> other = other_end(link.a, link.b);
    if (!other || !linear_endpoints[*other]) continue;
    const SaturatedVector force = saturate_norm(
        linear_link_force_world(me, *linear_endpoints[*other], link.rest_distance_m, gains),
        gains.max_link_force_N);
    out->links.push_back({LinkForce::Kind::kLinear, k, *other, force.value, force.saturated, detoured[*other]});
    out->total_world_N += force.value;
  }

  if (!reference_heading_rad) return;
  for (std::size_t k = 0; k < spec.torsional_links.size(); ++k) {
    const TorsionalLink& link = spec.torsional_links[k];
    const std::optional<RobotIndex> other = other_end(link.a, link.b);
    if (!other || !endpoints[*other]) continue;
    // The rest angle is that of the vector from a to b; seen from b the vector points the
    // other way, which adds pi to both theta and theta0 and leaves their difference alone.
    const double rest_angle_rad =
        link.a == self ? link.rest_angle_rad : link.rest_angle_rad + M_PI;
    const SaturatedVector force = saturate_norm(
        torsional_link_force_world(me, *endpoints[*other], rest_angle_rad, *reference_heading_rad, gains),
        gains.max_link_force_N);
    out->links.push_back({LinkForce::Kind::kTorsional, k, *other, force.value, force.saturated});
    out->total_world_N += force.value;
  }
}

}  // namespace formation
