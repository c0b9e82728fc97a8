// Times one follower control cycle of the formation stack and each of its stages, on a
// 181-beam SICK LMS200 scan of a 2 m corridor with a doorway, with two teammates, and the
// whole cycle in the narrow passage's funnel, its walls on every side.
// Each benchmark repeats and reports its median; run build/bin/control_cycle_benchmark.
#include <benchmark/benchmark.h>

#include "formation/config/load_formation_config.h"
#include "formation/control/formation_controller.h"
#include "formation/environment/environment_force.h"
#include "formation/environment/outlier_filter.h"
#include "formation/environment/scan_points.h"
#include "formation/environment/split_and_merge.h"
#include "formation/maps/load_map.h"
#include "formation/motion/motion_generator.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/segment_world.h"
#include "harness/sim/simulated_laser.h"

namespace formation {
namespace {

struct Scene {
  FormationConfig config;
  std::vector<std::optional<RobotState>> team;
  LaserScan scan;
};

// A corridor 2 m wide (y from -1 to 1 m) whose left wall has a 0.9 m doorway at x from
// -0.2 to 0.7 m.
harness::SegmentWorld corridor_with_doorway() {
  return harness::SegmentWorld({{{-10.0, -1.0}, {10.0, -1.0}},
                                {{-10.0, 1.0}, {-0.2, 1.0}},
                                {{0.7, 1.0}, {10.0, 1.0}},
                                {{-0.2, 1.0}, {-0.2, 2.0}},
                                {{0.7, 1.0}, {0.7, 2.0}}});
}

// The scenarios' laser: 181 beams over 180 degrees, 0.16 m ahead of the robot's centre.
harness::LaserSpec sick_lms200() {
  harness::LaserSpec laser;
  laser.T_robot_sensor.translation_m = {0.16, 0.0};
  return laser;
}

// The left follower of the triangle in that corridor, beside the doorway; the leader
// 1.2 m ahead, the other follower 0.9 m to the right.
const Scene& scene() {
  static const Scene s = [] {
    Scene scene;
    scene.config = load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
    const std::vector<Pose2> poses{{{1.2, 0.3}, 0.05}, {{0.0, 0.4}, 0.0}, {{0.1, -0.5}, -0.05}};
    for (const Pose2& pose : poses) {
      RobotState state;
      state.T_world_robot = pose;
      state.linear_velocity_mps = 0.3;
      state.stamp_s = 100.0;
      scene.team.push_back(state);
    }
    scene.scan = corridor_with_doorway().scan(poses[1], sick_lms200(), 100.0);
    return scene;
  }();
  return s;
}

// Times the controller's cycle on `input` from `now_s` on: the clock creeps forward so the
// data stays fresh (dt is clamped, the work is the same).
void time_cycles(benchmark::State& state, double now_s, FormationController* controller, ControlInput* input,
                 ControlOutput* out) {
  for (auto _ : state) {
    input->now_s = now_s;
    controller->step(*input, out);
    benchmark::DoNotOptimize(out->command);
    now_s += 1e-6;
  }
}

void BM_FollowerControlCycle(benchmark::State& state) {
  const Scene& s = scene();
  FormationController controller(s.config, 1);
  ControlInput input;
  input.own = *s.team[1];
  input.team = s.team;
  input.scan = &s.scan;
  ControlOutput out;
  double now = 100.0;
  time_cycles(state, now, &controller, &input, &out);
  state.counters["segments"] = static_cast<double>(out.diagnostics.scan.segments_robot.size());
  state.counters["influential"] = static_cast<double>(out.diagnostics.environment.influential.size());
  state.counters["points"] = static_cast<double>(out.diagnostics.scan.kept.points_robot_m.size());
}

// The same cycle after the follower has turned once round on the spot, a scan every 10
// degrees: the braking limit's memory (BrakingLimitOptions::return_memory_s) holds the
// corridor's walls behind the laser's view, and they count as returns.
void BM_FollowerControlCycleWithRememberedWalls(benchmark::State& state) {
  const Scene& s = scene();
  const harness::SegmentWorld corridor = corridor_with_doorway();
  const harness::LaserSpec laser = sick_lms200();
  FormationController controller(s.config, 1);
  ControlInput input;
  input.team = s.team;
  ControlOutput out;
  double now = 100.0;
  LaserScan scan;
  for (int k = 0; k <= 36; ++k, now += 0.05) {
    input.own = *s.team[1];
    input.own.T_world_robot.heading_rad = k * M_PI / 18.0;
    for (auto& mate : input.team) mate->stamp_s = now;
    input.own.stamp_s = now;
    scan = corridor.scan(input.own.T_world_robot, laser, now);
    input.scan = &scan;
    input.now_s = now;
    controller.step(input, &out);
  }
  time_cycles(state, now, &controller, &input, &out);
  state.counters["points"] = static_cast<double>(out.diagnostics.scan.kept.points_robot_m.size());
}

// The left follower of the triangle in the narrow passage's upper funnel
// (maps/narrow_passage), where the 4 m corridor narrows at 45 degrees into the 1.0 m zone:
// the funnel's wall ahead and to its left, the leader inside the zone, the other follower
// beside it at the lower funnel. It came in along the funnel over the last 4 s, a scan every
// 0.3 s (the experiment's cycle), so its memory holds the walls it passed. The scans are the
// harness's simulated laser on the map's own grid, with the teammates' bodies in view.
void BM_FollowerControlCycleInFunnel(benchmark::State& state) {
  const Scene& s = scene();
  const harness::GridWorld world(
      load_map_server_yaml(std::string(FORMATION_SOURCE_DIR) + "/maps/narrow_passage/narrow_passage.yaml"));
  harness::SimulatedLaser laser(harness::LaserModel{}, std::mt19937_64(7));
  const Footprint& footprint = s.config.robot.footprint;
  const Pose2 T_world_leader{{8.6, 0.0}, 0.0}, T_world_right{{7.0, -0.8}, 0.25};
  FormationController controller(s.config, 1);
  ControlInput input;
  input.team.assign(3, RobotState{});
  ControlOutput out;
  LaserScan scan;
  double now = 100.0;
  for (int k = 0; k <= 13; ++k, now += 0.3) {
    // From (5.4, 1.0) to (7.0, 0.6), turning 0.3 rad right: at the end the funnel's wall
    // (y = 8.5 m - x) is 0.3 m off its front left corner.
    const double f = k / 13.0;
    const Pose2 T_world_robot{{5.4 + 1.6 * f, 1.0 - 0.4 * f}, -0.3 * f};
    const std::vector<Pose2> poses{T_world_leader, T_world_robot, T_world_right};
    std::vector<harness::OrientedBox> bodies;
    for (std::size_t r = 0; r < poses.size(); ++r) {
      input.team[r]->T_world_robot = poses[r];
      input.team[r]->linear_velocity_mps = 0.1;
      input.team[r]->stamp_s = now;
      bodies.push_back(harness::place(footprint, poses[r]));
    }
    input.own = *input.team[1];
    scan = laser.scan(T_world_robot, now, world, bodies, 1, {}, 0.0);
    input.scan = &scan;
    input.now_s = now;
    controller.step(input, &out);
  }
  time_cycles(state, now, &controller, &input, &out);
  state.counters["points"] = static_cast<double>(out.diagnostics.scan.kept.points_robot_m.size());
  state.counters["remembered"] = static_cast<double>(out.diagnostics.remembered_returns);
  state.counters["segments"] = static_cast<double>(out.diagnostics.scan.segments_robot.size());
  // The scene is one the governor works in, not a stop: the free way ahead [m].
  state.counters["safe_stop"] = out.diagnostics.safe_stop == SafeStopReason::kNone ? 0.0 : 1.0;
  state.counters["free_ahead_m"] = out.diagnostics.free_distance_ahead_m;
}

void BM_ScanPoints(benchmark::State& state) {
  const Scene& s = scene();
  ScanPoints points;
  for (auto _ : state) {
    extract_scan_points(s.scan, s.config.scan.security_distance_m, &points);
    benchmark::DoNotOptimize(points.points_robot_m.data());
  }
}

ScanPoints scene_points() {
  ScanPoints points;
  extract_scan_points(scene().scan, scene().config.scan.security_distance_m, &points);
  return points;
}

// A cloud of `count` returns along a wall, as a scan at finer resolution gives.
std::vector<Eigen::Vector2d> wall_points(std::size_t count) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t k = 0; k < count; ++k) points.emplace_back(1.0, -1.5 + 3.0 * k / count);
  return points;
}

void BM_OutlierFilterOnWall(benchmark::State& state) {
  const auto points = wall_points(static_cast<std::size_t>(state.range(0)));
  OutlierFilter filter(scene().config.scan.outlier_filter);
  std::vector<std::size_t> kept;
  for (auto _ : state) {
    filter.filter(points, &kept);
    benchmark::DoNotOptimize(kept.data());
  }
}

void BM_OutlierFilter(benchmark::State& state, OutlierFilterKind kind) {
  const ScanPoints points = scene_points();
  OutlierFilterOptions options = scene().config.scan.outlier_filter;
  options.kind = kind;
  OutlierFilter filter(options);
  std::vector<std::size_t> kept;
  for (auto _ : state) {
    filter.filter(points.points_robot_m, &kept);
    benchmark::DoNotOptimize(kept.data());
  }
}

void BM_SplitAndMerge(benchmark::State& state) {
  const ScanPoints points = scene_points();
  for (auto _ : state) {
    auto segments = split_and_merge(points.points_robot_m, scene().config.scan.segmentation);
    benchmark::DoNotOptimize(segments.data());
  }
}

void BM_EnvironmentForce(benchmark::State& state) {
  const auto segments = split_and_merge(scene_points().points_robot_m, scene().config.scan.segmentation);
  const LeaderView leader{{1.2, -0.1}, 0.05};
  EnvironmentForce force;
  for (auto _ : state) {
    compute_environment_force(segments, leader, scene().config.environment, &force);
    benchmark::DoNotOptimize(force.total_robot_N);
  }
}

void BM_MotionGenerator(benchmark::State& state) {
  MotionGenerator generator(scene().config.robot.dynamics, scene().config.robot.limits);
  for (auto _ : state) {
    benchmark::DoNotOptimize(generator.advance({2.0, 0.5}, 0.1));
  }
}

constexpr int kRepetitions = 15;

BENCHMARK(BM_FollowerControlCycle)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FollowerControlCycleWithRememberedWalls)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FollowerControlCycleInFunnel)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanPoints)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OutlierFilter, radius, OutlierFilterKind::kRadius)
    ->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OutlierFilter, statistical, OutlierFilterKind::kStatistical)
    ->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OutlierFilterOnWall)->Arg(181)->Arg(361)
    ->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SplitAndMerge)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EnvironmentForce)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotionGenerator)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace formation

BENCHMARK_MAIN();
