// The paper asks for "a slightly overdamped behaviour" of the structure. One follower tied
// to a still leader by one linear link, driven through the motion generator, is the system
// m e'' + (2b/r + fd + kv) e' + ks e = 0: its step response must not overshoot.
#include <cmath>

#include <gtest/gtest.h>

#include "formation/control/controller_options.h"
#include "formation/motion/motion_generator.h"
#include "formation/structure/spring_damper.h"

namespace formation {
namespace {

double damping_ratio(const StructureGains& gains, const MotionModelParameters& model) {
  const double c = 2.0 * model.viscous_friction_Ns / model.wheel_radius_m +
                   gains.body_damping_Ns_per_m + gains.link_damping_Ns_per_m;
  return c / (2.0 * std::sqrt(gains.spring_stiffness_N_per_m * model.mass_kg));
}

TEST(OverdampedLink, DefaultGainsAreSlightlyOverdamped) {
  const double zeta = damping_ratio(StructureGains{}, MotionModelParameters{});
  EXPECT_GT(zeta, 1.0);
  EXPECT_LT(zeta, 1.2);
}

// Runs the follower towards a leader that jumped 1 m ahead; returns the largest position
// past the new rest point [m] and the final error [m].
std::pair<double, double> step_response(double dt_s, double duration_s) {
  StructureGains gains;
  gains.max_link_force_N = 1e9;
  MotionLimits limits;  // wide limits and no dead band: the linear system alone
  limits.max_forward_mps = limits.max_reverse_mps = 100.0;
  limits.max_linear_accel_mps2 = 1e6;
  limits.deadband_linear_mps = 0.0;
  MotionGenerator generator(MotionModelParameters{}, limits);

  const double rest_m = 1.5;
  const Eigen::Vector2d leader(1.0, 0.0);  // jumped from 0 to 1 m: the target is x = -0.5 m
  double x = -rest_m, v = 0.0, overshoot = 0.0;  // follower starts 1 m behind its target
  for (double t = 0.0; t < duration_s; t += dt_s) {
    const LinkEndpoint self{{x, 0.0}, {v, 0.0}}, other{leader, {0.0, 0.0}};
    const Eigen::Vector2d force = linear_link_force_world(self, other, rest_m, gains) +
                                  body_damping_force_world(self.v_world_mps, gains);
    const double v_before = generator.state().linear_mps;
    const MotionStep step = generator.advance(force, dt_s);
    // Position under the exact exponential velocity profile of the step.
    const double tau = generator.linear_time_constant_s();
    const double v_ss = generator.steady_state(force).linear_mps;
    x += v_ss * dt_s + (v_before - v_ss) * tau * (1.0 - std::exp(-dt_s / tau));
    v = step.state.linear_mps;
    overshoot = std::max(overshoot, x - (leader.x() - rest_m));
  }
  return {overshoot, std::abs(x - (leader.x() - rest_m))};
}

TEST(OverdampedLink, StepResponseNeverOvershootsAtFineSteps) {
  const auto [overshoot, final_error] = step_response(0.01, 30.0);
  EXPECT_LE(overshoot, 1e-6);
  EXPECT_LT(final_error, 1e-3);
}

TEST(OverdampedLink, StepResponseNeverOvershootsAtTheControlPeriod) {
  const auto [overshoot, final_error] = step_response(ControllerOptions{}.control_period_s, 30.0);
  EXPECT_LE(overshoot, 1e-6);
  EXPECT_LT(final_error, 1e-3);
}

}  // namespace
}  // namespace formation
