// A follower's control cycle fed an arbitrary scan: the ranges are the input's doubles
// (NaN, inf, negative, huge, or none at all), the scan's angles and the sensor's mounting
// come from its first bytes. Whatever the scan, the cycle must not crash and its command
// must be finite and within the robot's limits.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "formation/config/load_formation_config.h"
#include "formation/control/formation_controller.h"

namespace {

double take_double(const std::uint8_t*& data, std::size_t& size) {
  double value = 0.0;
  if (size >= sizeof value) {
    std::memcpy(&value, data, sizeof value);
    data += sizeof value;
    size -= sizeof value;
  } else {
    size = 0;
  }
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const formation::FormationConfig config =
      formation::load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
  formation::LaserScan scan;
  scan.stamp_s = 1.0;
  scan.start_angle_rad = take_double(data, size);
  scan.angle_increment_rad = take_double(data, size);
  scan.max_range_m = take_double(data, size);
  scan.min_range_m = take_double(data, size);
  scan.T_robot_sensor.translation_m.x() = take_double(data, size);
  scan.T_robot_sensor.heading_rad = take_double(data, size);
  while (size >= sizeof(double) && scan.ranges_m.size() < 4000) scan.ranges_m.push_back(take_double(data, size));

  std::vector<std::optional<formation::RobotState>> team(3);
  for (std::size_t k = 0; k < 3; ++k) {
    formation::RobotState s;
    s.T_world_robot.translation_m = config.shape_offsets_leader_m[k];
    s.stamp_s = 1.0;
    team[k] = s;
  }
  formation::FormationController controller(config, 1);
  formation::ControlInput input;
  input.now_s = 1.0;
  input.own = *team[1];
  input.scan = &scan;
  input.team = team;
  formation::ControlOutput out;
  controller.step(input, &out);
  const formation::MotionLimits& l = config.robot.limits;
  const double v = out.command.linear_mps, w = out.command.angular_radps;
  if (!std::isfinite(v) || !std::isfinite(w) || v > l.max_forward_mps + 1e-9 || v < -l.max_reverse_mps - 1e-9 ||
      std::abs(w) > l.max_angular_radps + 1e-9) {
    std::abort();
  }
  return 0;
}
