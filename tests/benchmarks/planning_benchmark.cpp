// Times the leader's planners on the settings of the reference figures: E* on a
// 200 x 200 grid of 0.5 m cells with 20 random buildings, start and goal in opposite
// corners; D* Lite on its 160 x 160 window after one new scan; one ND step on a 181-beam
// scan. Each benchmark repeats and reports its median.
#include <random>

#include <benchmark/benchmark.h>

#include "formation/environment/scan_points.h"
#include "formation/planning/dstar_lite.h"
#include "formation/planning/estar_planner.h"
#include "formation/planning/local_obstacle_map.h"
#include "formation/planning/nearness_diagram.h"
#include "harness/sim/corridor_with_door.h"
#include "random_buildings.h"

namespace formation {
namespace {

const Eigen::Vector2d kStart(2.0, 2.0), kGoal(98.0, 98.0);

EStarPlanner city() {
  GridGeometry g;
  g.resolution_m = 0.5;
  g.width = g.height = 200;
  EStarPlanner planner(g, EStarOptions{});
  std::mt19937 rng(7);
  for (const CellIndex& c : testing::random_buildings(&rng, g, 20)) planner.set_blocked(c, true);
  return planner;
}

void BM_EStarFromScratch(benchmark::State& state) {
  EStarPlanner planner = city();
  std::size_t expanded = 0;
  for (auto _ : state) {
    planner.set_goal(kGoal);
    expanded = planner.repair_all();
    benchmark::DoNotOptimize(planner.value({4, 4}));
  }
  state.counters["cells_expanded"] = static_cast<double>(expanded);
}

void BM_EStarRepairAfterBlock(benchmark::State& state) {
  EStarPlanner solved = city();
  solved.set_goal(kGoal);
  solved.repair_all();
  // A 2 m x 2 m block (4 x 4 cells) across the middle of the path.
  const std::vector<Eigen::Vector2d> path = solved.extract_path(kStart);
  const CellIndex middle = solved.geometry().cell_of(path[path.size() / 2]);
  std::size_t expanded = 0;
  for (auto _ : state) {
    state.PauseTiming();
    EStarPlanner planner = solved;
    state.ResumeTiming();
    for (int y = middle.y - 2; y < middle.y + 2; ++y) {
      for (int x = middle.x - 2; x < middle.x + 2; ++x) planner.set_blocked({x, y}, true);
    }
    expanded = planner.repair_until(kStart);
    benchmark::DoNotOptimize(planner.value({4, 4}));
  }
  state.counters["cells_expanded"] = static_cast<double>(expanded);
}

void BM_DStarReplanAfterScan(benchmark::State& state) {
  const harness::CorridorWithDoor corridor;
  const harness::SegmentWorld world = corridor.world();
  harness::LaserSpec laser;
  LocalObstacleMap map(160, 0.05, InflationProfile::blocking(0.30));
  DStarLite dstar(map);
  std::vector<CellIndex> flipped, entered;
  const Pose2 a{{8.0, 0.0}, 0.2}, b{{8.05, 0.01}, 0.21};
  map.move_to(map.window().min_cell_centred_on(a.translation_m), &flipped, &entered);
  map.integrate(world.scan(a, laser, 0.0), a, &flipped);
  dstar.set_goal(map.window().cell_of({11.5, 1.0}));
  dstar.plan(map.window().cell_of(a.translation_m));
  bool at_b = false;
  std::size_t expanded = 0;
  for (auto _ : state) {
    // The leader moved 5 cm and took a new scan: integrate it and replan.
    const Pose2& pose = at_b ? a : b;
    at_b = !at_b;
    flipped.clear();
    map.integrate(world.scan(pose, laser, 0.0), pose, &flipped);
    dstar.cells_changed(flipped);
    benchmark::DoNotOptimize(dstar.plan(map.window().cell_of(pose.translation_m), &expanded));
  }
  state.counters["cells_expanded"] = static_cast<double>(expanded);
}

void BM_NearnessDiagramStep(benchmark::State& state) {
  std::vector<harness::Wall> walls = harness::CorridorWithDoor{}.world().walls();
  for (const harness::Wall& w : harness::block_walls(9.0, -1.0, 9.4, -0.5)) walls.push_back(w);
  const Pose2 pose{{8.0, 0.3}, 0.1};
  ScanPoints points;
  extract_scan_points(harness::SegmentWorld(walls).scan(pose, harness::LaserSpec{}, 0.0), 100.0, &points);
  NearnessDiagram nd(NearnessDiagramOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(nd.step(points.points_robot_m, {3.5, 0.8}));
}

constexpr int kRepetitions = 11;

BENCHMARK(BM_EStarFromScratch)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EStarRepairAfterBlock)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DStarReplanAfterScan)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearnessDiagramStep)->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace formation

BENCHMARK_MAIN();
