#include "formation/control/safety_governor.h"

#include <algorithm>
#include <cmath>

namespace formation {
namespace {

// The own track a backing-off follower may drive back over: poses 2 cm or 2 degrees
// apart, the newest 300 of them (half a metre of straight track takes 25, a half turn on
// the spot 90).
constexpr std::size_t kTrackCapacity = 300;
constexpr double kTrackSpacing_m = 0.02;
constexpr double kTrackSpacing_rad = 2.0 * M_PI / 180.0;

}  // namespace

SafetyGovernor::SafetyGovernor(const SafetyGovernorOptions& options, const FormationSpec& spec,
                               const std::vector<Eigen::Vector2d>& shape_offsets_leader_m, RobotIndex self,
                               const RobotModel& robot)
    : options_(options),
      robot_(robot),
      braking_limit_(options.braking_limit, robot),
      give_way_(options.give_way, spec, shape_offsets_leader_m, self, robot.footprint),
      stall_relief_(options.stall_relief),
      own_track_(kTrackCapacity, kTrackSpacing_m, kTrackSpacing_rad) {}

void SafetyGovernor::forget() {
  braking_limit_.forget();
  own_track_.clear();
}

void SafetyGovernor::assess(const ControlInput& input, const InputCheck& inputs, const MemoryFrame::Update& frame,
                            ControlDiagnostics* diag) {
  const StallReliefOptions& stall = options_.stall_relief;
  // The own track is read only by a back-off.
  if (stall.enabled && stall.back_off) own_track_.record(frame.T_memory_robot);
  giving_way_ = give_way_.yields_to_teammate(input, inputs);
  stall_ = stall.enabled ? stall_relief_.update(input.now_s, input.own.T_world_robot.translation_m, giving_way_)
                         : StallResponse::kNone;
  diag->giving_way = giving_way_;
  diag->stall_relief = stall_ == StallResponse::kRelief;
}

SpeedCaps SafetyGovernor::limit(const ControlInput& input, const InputCheck& inputs, const LaserScan* placed_scan,
                                const MemoryFrame::Update& frame, const MotionGenerator& motion, double dt_s,
                                double hold_s, ControlDiagnostics* diag) {
  SpeedCaps caps;
  if (braking_limit_on() && placed_scan != nullptr) {
    caps = braking_limit_.limit(input, inputs, *placed_scan, frame, motion, dt_s, hold_s, diag);
  }
  if (giving_way_) caps.max_forward_mps = std::min(caps.max_forward_mps, options_.give_way.speed_mps);
  return caps;
}

std::optional<SafetyGovernor::BackOff> SafetyGovernor::back_off(const ControlInput& input,
                                                                const MemoryFrame::Update& frame, bool has_scan,
                                                                double hold_s, ControlDiagnostics* diag) {
  if (stall_ != StallResponse::kBackOff) return std::nullopt;
  // Back over the own track, as far as it and what the braking limit knows of behind
  // (remembered returns, teammates' zones) allow, stop margin off: along the arc back to
  // where the robot was a back-off's length ago when that has the room of straight back
  // (a robot that turned after it came has its back to ground it never covered), else
  // straight. A robot that cannot reverse at all has no room.
  double room_m = 0.0;
  double curvature_per_m = 0.0;
  const double max_reverse_mps = robot_.limits.max_reverse_mps;
  if (braking_limit_on() && has_scan && max_reverse_mps > 0.0) {
    const double reach_m = options_.stall_relief.back_off_distance_m;
    const auto room_along_m = [&](double curvature) {
      return std::min(own_track_.free_distance_back_m(frame.T_memory_robot, robot_.footprint, reach_m,
                                                      BrakingLimit::kArcStep_m, curvature),
                      braking_limit_.free_distance_back_m(reach_m, curvature));
    };
    room_m = room_along_m(0.0);
    const double toward_m = way_back_curvature_per_m(frame, reach_m);
    if (toward_m != 0.0) {
      const double curved_room_m = room_along_m(toward_m);
      if (curved_room_m >= room_m) {
        room_m = curved_room_m;
        curvature_per_m = toward_m;
      }
    }
  }
  const double speed_mps = std::min({options_.stall_relief.back_off_speed_mps, max_reverse_mps,
                                     stopping_speed(room_m, robot_.limits.max_linear_accel_mps2, hold_s)});
  // Room for a speed inside the base's dead band is no room: the robot would not move.
  if (room_m >= BrakingLimit::kArcStep_m && speed_mps >= robot_.limits.deadband_linear_mps) {
    diag->stall_back_off = true;
    diag->back_off_room_m = room_m;
    diag->back_off_curvature_per_m = curvature_per_m;
    return BackOff{speed_mps, curvature_per_m};
  }
  stall_relief_.stop_back_off(input.now_s, input.own.T_world_robot.translation_m);
  return std::nullopt;
}

double SafetyGovernor::way_back_curvature_per_m(const MemoryFrame::Update& frame, double reach_m) const {
  // The arc backwards through the point, as pure pursuit's (kappa = 2 y / d^2), no tighter
  // than a turn about a centre beside the footprint: tighter, it is a turn on the spot.
  const std::optional<Eigen::Vector2d> way_back_robot_m = own_track_.way_back_robot_m(frame.T_memory_robot, reach_m);
  if (!way_back_robot_m || way_back_robot_m->x() >= 0.0) return 0.0;
  const double tightest_per_m = 2.0 / robot_.footprint.width_m;
  return std::clamp(2.0 * way_back_robot_m->y() / way_back_robot_m->squaredNorm(), -tightest_per_m, tightest_per_m);
}

}  // namespace formation
