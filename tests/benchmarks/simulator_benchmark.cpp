// The simulator's speed, against the figures of Stage 4.3 that the harness issue gives.
//
// BM_WanderingTeam is Stage's setting: N Pioneers with 180-beam 8 m SICK lasers wandering a
// 16 m cave (maps/benchmark/cave, ours, of the size of Stage's cave bitmap), 100 ms steps,
// one thread, no verification. One iteration is one 100 ms step of every robot: localise,
// radio exchange, scan, a wander rule in the manner of Stage's `wander` controller, and
// physics. The counter `real_time_factor` is simulated seconds per wall-clock second.
//
// BM_DefaultScenario is the default experiment run as the harness runs it: the
// formation stack on 3 robots, 10 ms physics, full FCL verification. BM_PaperExperiment
// runs each of the paper's three experiments the same way, in full. BM_FormationScaling
// runs wedges of N robots, 1.5 m apart, for 120 s towards a goal 50 m off across open
// ground (80 m x 80 m at 0.1 m), with the same stack and verification;
// `us_per_robot_cycle` is wall time per robot and control cycle.
//
// Run build/bin/simulator_benchmark; figures in RESULTS.md beside this file.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "formation/maps/load_map.h"
#include "harness/run/experiment_runner.h"
#include "harness/scenario/load_scenario.h"
#include "harness/scenario/quick_scenario.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/simulated_team.h"

namespace harness {
namespace {

const std::string kSource = FORMATION_SOURCE_DIR;

const formation::OccupancyMap& cave() {
  static const formation::OccupancyMap map = formation::load_map_server_yaml(kSource + "/maps/benchmark/cave.yaml");
  return map;
}

// N start poses on a 0.75 m lattice, each with 0.36 m of free space around it (a footprint's
// half diagonal), picked in a
// seeded order: robots spread over the whole cave.
std::vector<formation::Pose2> wander_starts(const GridWorld& world, std::size_t count) {
  std::vector<formation::Pose2> candidates;
  const formation::GridGeometry& g = world.geometry();
  const double x_end = g.origin_world_m.x() + g.width * g.resolution_m;
  const double y_end = g.origin_world_m.y() + g.height * g.resolution_m;
  for (double y = g.origin_world_m.y() + 0.5; y < y_end - 0.5; y += 0.75) {
    for (double x = g.origin_world_m.x() + 0.5; x < x_end - 0.5; x += 0.75) {
      bool clear = true;
      for (double dy = -0.36; dy <= 0.36 && clear; dy += g.resolution_m) {
        for (double dx = -0.36; dx <= 0.36 && clear; dx += g.resolution_m) {
          clear = !world.occupied_at({x + dx, y + dy});
        }
      }
      if (clear) candidates.push_back({{x, y}, 0.0});
    }
  }
  std::mt19937_64 order(1);
  std::shuffle(candidates.begin(), candidates.end(), order);
  if (candidates.size() < count) throw std::runtime_error("the cave has room for fewer robots than asked");
  candidates.resize(count);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  for (formation::Pose2& pose : candidates) pose.heading_rad = heading(order);
  return candidates;
}

// Forward at 0.4 m/s; with something within 0.8 m in the front 60 degrees, turn on the
// spot towards the freer half of the scan.
formation::VelocityCommand wander(const formation::LaserScan& scan) {
  double front = scan.max_range_m, left = 0.0, right = 0.0;
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double angle = scan.beam_angle_rad(k), range = scan.ranges_m[k];
    if (std::abs(angle) < M_PI / 6) front = std::min(front, range);
    (angle > 0.0 ? left : right) += range;
  }
  if (front < 0.8) return {0.0, left > right ? 0.6 : -0.6};
  return {0.4, 0.0};
}

void BM_WanderingTeam(benchmark::State& state) {
  const GridWorld world(cave());
  TeamModels models;
  models.laser.angle_increment_rad = M_PI / 179.0;  // 180 beams over 180 degrees
  const std::size_t robots = static_cast<std::size_t>(state.range(0));
  SimulatedTeam team(wander_starts(world, robots), models, 1);
  const double step_s = 0.1;
  double now = 0.0;
  for (auto _ : state) {
    team.localise_and_exchange(now);
    for (std::size_t k = 0; k < robots; ++k) team.command(k, wander(team.scan(k, now, world, {}, 0.0)));
    team.physics_step(step_s);
    now += step_s;
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(step_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// One 180-beam scan of the walls alone, from each of 50 fixed poses in the cave: the ray
// caster on a workload that does not depend on where wandering took the robots.
void BM_CaveScan(benchmark::State& state) {
  const GridWorld world(cave());
  LaserModel model;
  model.angle_increment_rad = M_PI / 179.0;
  SimulatedLaser laser(model, std::mt19937_64(1));
  const std::vector<formation::Pose2> poses = wander_starts(world, 50);
  for (auto _ : state) {
    for (const formation::Pose2& pose : poses) {
      benchmark::DoNotOptimize(laser.scan(pose, 0.0, world, {}, kNoOwnBody, {}, 0.0).ranges_m.data());
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * poses.size()));
}

// Runs `scenario` once per iteration; the counter is simulated seconds per wall second.
void run_each_iteration(benchmark::State& state, const Scenario& scenario) {
  double sim_s = 0.0;
  for (auto _ : state) {
    const RunResult result = run_scenario(scenario);
    sim_s += result.sim_time_s;
    benchmark::DoNotOptimize(result.min_clearance_m);
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

void BM_DefaultScenario(benchmark::State& state) {
  run_each_iteration(state, load_scenario(kSource + "/maps/demo/narrowing_corridor.scenario.yaml"));
}

const char* const kPaperExperiments[] = {"three_corridors/three_corridors", "campus/campus",
                                         "narrow_passage/narrow_passage"};

void BM_PaperExperiment(benchmark::State& state) {
  const std::string name = kPaperExperiments[state.range(0)];
  state.SetLabel(name.substr(name.find('/') + 1));
  run_each_iteration(state, load_scenario(kSource + "/maps/" + name + ".scenario.yaml"));
}

// 80 m x 80 m of free ground at 0.1 m, walled round.
formation::OccupancyMap open_ground() {
  formation::OccupancyMap map;
  map.source = map.image_path = "<open ground>";
  map.geometry.resolution_m = 0.1;
  map.geometry.width = map.geometry.height = 800;
  map.cells.assign(map.geometry.cell_count(), formation::CellOccupancy::kFree);
  for (int k = 0; k < 800; ++k) {
    for (const formation::CellIndex c : {formation::CellIndex{k, 0}, formation::CellIndex{k, 799},
                                         formation::CellIndex{0, k}, formation::CellIndex{799, k}}) {
      map.cells[map.geometry.linear(c)] = formation::CellOccupancy::kOccupied;
    }
  }
  return map;
}

void BM_FormationScaling(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  Scenario scenario = load_scenario(kSource + "/maps/demo/narrowing_corridor.scenario.yaml");
  scenario.world_map = scenario.leader_map = open_ground();
  scenario.formation = quick_formation(QuickShape::kWedge, robots, 1.5);
  // The 30-robot wedge reaches 16 m behind its leader and 22 m to each side.
  scenario.T_world_leader_start = formation::Pose2{{25.0, 40.0}, 0.0};
  scenario.goal_world_m = {75.0, 40.0};
  scenario.duration_s = 120.0;
  double sim_s = 0.0, wall_s = 0.0, robot_cycles = 0.0;
  for (auto _ : state) {
    const RunResult result = run_scenario(scenario);
    if (!result.collision_free) state.SkipWithError(result.collision_description.c_str());
    sim_s += result.sim_time_s;
    wall_s += result.wall_time_s;
    robot_cycles += static_cast<double>(robots) * static_cast<double>(result.control_cycles);
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["us_per_robot_cycle"] = 1e6 * wall_s / std::max(1.0, robot_cycles);
}

constexpr int kRepetitions = 5;
BENCHMARK(BM_CaveScan)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WanderingTeam)->Arg(3)->Arg(10)->Arg(100)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultScenario)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_PaperExperiment)->DenseRange(0, 2)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_FormationScaling)->Arg(3)->Arg(5)->Arg(10)->Arg(30)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace harness

BENCHMARK_MAIN();
