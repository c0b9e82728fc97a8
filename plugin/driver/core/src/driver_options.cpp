#include "formation/driver/driver_options.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "formation/config/config_error.h"
#include "formation/config/load_formation_config.h"
#include "formation/maps/load_map.h"

namespace formation::driver {
namespace {

constexpr double kDegree = M_PI / 180.0;

class Reader {
 public:
  explicit Reader(const CfgSource& cfg) : cfg_(cfg) {}

  [[noreturn]] void fail(const std::string& option, const std::string& problem) const {
    throw ConfigError(cfg_.where(), option, problem);
  }

  bool has(const std::string& option) const { return cfg_.value_count(option) > 0; }

  std::string text(const std::string& option) const {
    expect_count(option, 1);
    return cfg_.value(option, 0);
  }

  double number(const std::string& option, int index) const {
    const std::string value = cfg_.value(option, index);
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || errno != 0 || !std::isfinite(x)) {
      fail(option, "value " + std::to_string(index) + " must be a number, got '" + value + "'");
    }
    return x;
  }

  void expect_count(const std::string& option, int count) const {
    const int n = cfg_.value_count(option);
    if (n != count) {
      fail(option, "needs " + std::to_string(count) + (count == 1 ? " value" : " values") + ", got " + std::to_string(n));
    }
  }

  // Reads option `option` as `count` numbers into `out`, when the block sets it.
  template <std::size_t N>
  bool numbers(const std::string& option, std::array<double, N>* out) const {
    if (!has(option)) return false;
    expect_count(option, static_cast<int>(N));
    for (std::size_t i = 0; i < N; ++i) (*out)[i] = number(option, static_cast<int>(i));
    return true;
  }

  void positive(const std::string& option, double value, const std::string& part = "") const {
    if (!(value > 0.0)) fail(option, (part.empty() ? "" : part + " ") + "must be > 0, got " + format(value));
  }
  void non_negative(const std::string& option, double value, const std::string& part = "") const {
    if (!(value >= 0.0)) fail(option, (part.empty() ? "" : part + " ") + "must be >= 0, got " + format(value));
  }

  std::string path(const std::string& option) const {
    if (text(option).empty()) fail(option, "must name a file");
    return cfg_.file_value(option);
  }

  static std::string format(double x) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%g", x);
    return buffer;
  }

 private:
  const CfgSource& cfg_;
};

}  // namespace

DriverOptions parse_driver_options(const CfgSource& cfg) {
  const Reader in(cfg);
  DriverOptions options;
  if (!in.has("config")) in.fail("config", "is required: the formation config file (YAML)");
  if (!in.has("robot")) in.fail("robot", "is required: this robot's name in the formation config");
  const std::string config_path = in.path("config");
  options.formation = load_formation_config(config_path);  // throws, naming the YAML file
  FormationConfig& f = options.formation;

  options.robot_name = in.text("robot");
  const auto& names = f.formation.robot_names;
  const auto found = std::find(names.begin(), names.end(), options.robot_name);
  if (found == names.end()) {
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
    in.fail("robot", "'" + options.robot_name + "' is not a robot of " + config_path + " (" + list + ")");
  }
  options.self = static_cast<RobotIndex>(found - names.begin());
  options.is_leader = options.self == f.formation.leader;
  if (in.has("role")) {
    const std::string role = in.text("role");
    if (role != "leader" && role != "follower") in.fail("role", "must be leader or follower, got '" + role + "'");
    if ((role == "leader") != options.is_leader) {
      in.fail("role", "'" + role + "' contradicts " + config_path + ", whose leader is '" + names[f.formation.leader] + "'");
    }
  }

  std::array<double, 4> gains{};
  if (in.numbers("gains", &gains)) {
    const char* parts[] = {"ks", "kv", "kro", "fd"};
    for (int i = 0; i < 4; ++i) in.non_negative("gains", gains[i], parts[i]);
    f.gains.spring_stiffness_N_per_m = gains[0];
    f.gains.link_damping_Ns_per_m = gains[1];
    f.gains.torsional_stiffness_Nm_per_rad = gains[2];
    f.gains.body_damping_Ns_per_m = gains[3];
  }
  std::array<double, 2> pair{};
  if (in.numbers("max_speed", &pair)) {
    in.positive("max_speed", pair[0], "linear");
    in.positive("max_speed", pair[1], "angular");
    f.robot.limits.max_forward_mps = pair[0];
    f.robot.limits.max_angular_radps = pair[1] * kDegree;
  }
  if (in.numbers("max_accel", &pair)) {
    in.positive("max_accel", pair[0], "linear");
    in.positive("max_accel", pair[1], "angular");
    f.robot.limits.max_linear_accel_mps2 = pair[0];
    f.robot.limits.max_angular_accel_radps2 = pair[1] * kDegree;
  }
  if (in.numbers("deadband", &pair)) {
    in.non_negative("deadband", pair[0], "linear");
    in.non_negative("deadband", pair[1], "angular");
    f.robot.limits.deadband_linear_mps = pair[0];
    f.robot.limits.deadband_angular_radps = pair[1] * kDegree;
  }
  std::array<double, 1> one{};
  if (in.numbers("security_distance", &one)) {
    in.positive("security_distance", one[0]);
    f.scan.security_distance_m = one[0];
  }
  if (in.numbers("outlier_radius", &one)) {
    in.positive("outlier_radius", one[0]);
    f.scan.outlier_filter.radius_m = one[0];
  }
  if (in.numbers("goal_tol", &one)) {
    in.positive("goal_tol", one[0]);
    f.planner.goal_tolerance_m = one[0];
    f.attraction.goal_tolerance_m = one[0];
  }
  if (in.numbers("control_period", &one)) {
    in.positive("control_period", one[0]);
    f.controller.control_period_s = one[0];
  }
  if (in.numbers("stale_timeout", &one)) {
    in.positive("stale_timeout", one[0]);
    f.controller.inputs.teammate_timeout_s = one[0];
  }
  if (in.numbers("command_latency", &one)) {
    in.non_negative("command_latency", one[0]);
    f.robot.command_latency_s = one[0];
  }
  if (in.numbers("scan_timeout", &one)) {
    in.positive("scan_timeout", one[0]);
    f.controller.inputs.scan_timeout_s = one[0];
  }
  if (in.has("safe_behaviour")) {
    const std::string behaviour = in.text("safe_behaviour");
    if (behaviour == "brake") {
      f.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kBrake;
    } else if (behaviour == "drop_links") {
      f.controller.inputs.stale_teammate_policy = StaleTeammatePolicy::kDropLinks;
    } else {
      in.fail("safe_behaviour", "must be brake or drop_links, got '" + behaviour + "'");
    }
  }
  if (in.has("odometry")) {
    const std::string source = in.text("odometry");
    if (source != "output" && source != "none") in.fail("odometry", "must be output or none, got '" + source + "'");
    options.odometry_from_output = source == "output";
  }
  if (in.has("map")) {
    if (!options.is_leader) in.fail("map", "is for the leader's planner; '" + options.robot_name + "' is a follower");
    options.leader_map = load_map_server_yaml(in.path("map"));  // throws, naming the map file
  }
  std::array<double, 3> goal{};
  if (in.numbers("goal", &goal)) {
    if (!options.is_leader) in.fail("goal", "is for the leader; '" + options.robot_name + "' is a follower");
    options.initial_goal = GoalPose{{goal[0], goal[1]}, goal[2] * kDegree};
  }
  return options;
}

}  // namespace formation::driver
