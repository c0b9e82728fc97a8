// Which FCL geometry the verification should give the environment: the map's walls as
// merged boxes in a broad-phase manager (what CollisionWorld uses), or FCL's OcTree over the
// OctoMap of the walls (what `run --octomap` writes). The query is the one the verifier
// makes at each physics step: the distance from a Pioneer's footprint to the nearest wall,
// from 40 poses along the default experiment's corridor.
//
// Run build/bin/verification_benchmark; figures in RESULTS.md beside this file.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include <fcl/fcl.h>
#include <octomap/OcTree.h>

#include "formation/maps/load_map.h"
#include "harness/verify/collision_world.h"
#include "harness/verify/octomap_export.h"

namespace harness {
namespace {

const formation::OccupancyMap& corridor() {
  static const formation::OccupancyMap map =
      formation::load_map_server_yaml(std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.yaml");
  return map;
}

std::vector<OrientedBox> footprints() {
  std::vector<OrientedBox> boxes;
  for (int k = 0; k < 40; ++k) boxes.push_back({formation::Pose2{{-2.0 + 0.75 * k, 0.3 * std::sin(0.7 * k)}, 0.1 * k}, 0.51, 0.50});
  return boxes;
}

void BM_ClearanceMergedBoxes(benchmark::State& state) {
  const CollisionWorld world(corridor(), 1.0);
  const std::vector<OrientedBox> boxes = footprints();
  for (auto _ : state) {
    for (const OrientedBox& box : boxes) benchmark::DoNotOptimize(world.clearance_m(box));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * boxes.size()));
  state.counters["wall_boxes"] = static_cast<double>(world.wall_box_count());
}

void BM_ClearanceOcTree(benchmark::State& state) {
  const std::string path = "verification_benchmark_environment.bt";
  write_environment_octree(corridor(), 1.0, path);
  auto tree = std::make_shared<const octomap::OcTree>(path);
  std::remove(path.c_str());
  const fcl::CollisionObjectd environment(std::make_shared<fcl::OcTreed>(tree));
  const std::vector<OrientedBox> boxes = footprints();
  const CollisionWorld reference(corridor(), 1.0);
  double largest_difference = 0.0;
  for (auto _ : state) {
    for (const OrientedBox& box : boxes) {
      fcl::Transform3d tf = fcl::Transform3d::Identity();
      tf.linear() = Eigen::AngleAxisd(box.T_world_box.heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      tf.translation() = Eigen::Vector3d(box.T_world_box.translation_m.x(), box.T_world_box.translation_m.y(), 0.5);
      const fcl::CollisionObjectd robot(std::make_shared<fcl::Boxd>(box.length_m, box.width_m, 0.4), tf);
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(&robot, &environment, request, result);
      benchmark::DoNotOptimize(result.min_distance);
      largest_difference = std::max(largest_difference, std::abs(std::max(0.0, result.min_distance) - reference.clearance_m(box)));
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * boxes.size()));
  state.counters["max_difference_m"] = largest_difference;
}

BENCHMARK(BM_ClearanceMergedBoxes)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClearanceOcTree)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace harness

BENCHMARK_MAIN();
