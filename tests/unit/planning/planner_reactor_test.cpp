// The planner-reactor's statuses: bad goals, bad scans, stuck, replans, and the stop the
// controller makes of them.
#include "formation/planning/planner_reactor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "formation/config/load_formation_config.h"
#include "formation/control/formation_controller.h"
#include "harness/sim/corridor_with_door.h"

namespace formation {
namespace {

struct Scene {
  harness::CorridorWithDoor corridor;
  harness::SegmentWorld world = corridor.world();
  OccupancyGrid prior = world.rasterise(corridor.grid(0.5));
  harness::LaserSpec laser;
};

RobotState at(double x, double y, double heading = 0.0) {
  RobotState state;
  state.T_world_robot = Pose2{{x, y}, heading};
  return state;
}

TEST(PlannerReactor, GoalOutsideTheMapStops) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({500.0, 0.0});
  const LaserScan scan = s.world.scan(Pose2{}, s.laser, 0.0);
  const Attraction a = planner.compute(at(0, 0), &scan, 0.0);
  EXPECT_EQ(a.status, AttractionStatus::kGoalOutsideMap);
  EXPECT_EQ(a.force_world_N, Eigen::Vector2d::Zero());
  EXPECT_TRUE(requires_stop(a.status));
  planner.set_goal({std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_EQ(planner.compute(at(0, 0), &scan, 0.0).status, AttractionStatus::kGoalOutsideMap);
}

TEST(PlannerReactor, GoalInsideAnObstacleStops) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({10.1, -1.0});  // inside the cross wall
  const LaserScan scan = s.world.scan(Pose2{}, s.laser, 0.0);
  EXPECT_EQ(planner.compute(at(0, 0), &scan, 0.0).status, AttractionStatus::kGoalInObstacle);
}

TEST(PlannerReactor, UnreachableGoalStops) {
  Scene s;
  s.corridor.door_low_y_m = s.corridor.door_high_y_m = 0.5;  // no door at all
  s.world = s.corridor.world();
  s.prior = s.world.rasterise(s.corridor.grid(0.5));
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  const LaserScan scan = s.world.scan(Pose2{}, s.laser, 0.0);
  const Attraction a = planner.compute(at(0, 0), &scan, 0.0);
  EXPECT_EQ(a.status, AttractionStatus::kGoalUnreachable);
  EXPECT_FALSE(planner.status().plan_valid);
}

TEST(PlannerReactor, MissingEmptyOrAllNanScansStop) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  EXPECT_EQ(planner.compute(at(0, 0), nullptr, 0.0).status, AttractionStatus::kNoScan);
  LaserScan empty = s.world.scan(Pose2{}, s.laser, 0.0);
  empty.ranges_m.clear();
  EXPECT_EQ(planner.compute(at(0, 0), &empty, 0.0).status, AttractionStatus::kNoScan);
  LaserScan nan = s.world.scan(Pose2{}, s.laser, 0.0);
  for (double& r : nan.ranges_m) r = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner.compute(at(0, 0), &nan, 0.0).status, AttractionStatus::kNoScan);
  // A good scan afterwards: planning resumes.
  const LaserScan good = s.world.scan(Pose2{}, s.laser, 0.0);
  EXPECT_EQ(planner.compute(at(0, 0), &good, 0.0).status, AttractionStatus::kDriving);
}

TEST(PlannerReactor, DrivesTowardsTheDoorAndReportsItsPlans) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  const LaserScan scan = s.world.scan(Pose2{{8.0, 0.0}, 0.0}, s.laser, 0.0);
  const Attraction a = planner.compute(at(8.0, 0.0), &scan, 0.0);
  ASSERT_EQ(a.status, AttractionStatus::kDriving);
  const PlannerStatus& st = planner.status();
  EXPECT_TRUE(st.plan_valid);
  const std::vector<Eigen::Vector2d> global_path = planner.plan_path_world_m();
  ASSERT_FALSE(global_path.empty());
  ASSERT_FALSE(st.local_path.empty());
  EXPECT_EQ(global_path.back(), Eigen::Vector2d(20.0, 0.0));
  // The path ahead, which the local level reads, is the whole path's beginning.
  ASSERT_FALSE(st.global_path_ahead.empty());
  ASSERT_LT(st.global_path_ahead.size(), global_path.size());
  EXPECT_TRUE(std::equal(st.global_path_ahead.begin(), st.global_path_ahead.end(), global_path.begin()));
  // The global path crosses the wall through the door.
  bool through_door = false;
  for (const Eigen::Vector2d& p : global_path) {
    if (p.x() > 10.0 && p.x() < 10.2) through_door |= p.y() > 0.2 && p.y() < 1.8;
  }
  EXPECT_TRUE(through_door);
  EXPECT_GT(a.force_world_N.x(), 0.0);  // forwards,
  EXPECT_GT(a.force_world_N.y(), 0.0);  // and to the left, towards the door
  EXPECT_LE(a.force_world_N.norm(), PlannerReactorOptions{}.max_force_N + 1e-9);
}

TEST(PlannerReactor, ObstacleAcrossThePathCausesAReplan) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  // Beyond the door the path runs along y = 0 or so; a box appears across it at x = 14.
  std::vector<harness::Wall> walls = s.world.walls();
  for (const harness::Wall& w : harness::block_walls(14.0, -1.0, 14.6, 1.2)) walls.push_back(w);
  const harness::SegmentWorld blocked(walls);
  const RobotState leader = at(11.5, 0.5);
  const LaserScan before = s.world.scan(leader.T_world_robot, s.laser, 0.0);
  planner.compute(leader, &before, 0.0);
  ASSERT_TRUE(planner.status().plan_valid);
  EXPECT_EQ(planner.status().replans, 0u);
  for (int k = 0; k < 3; ++k) {
    const LaserScan after = blocked.scan(leader.T_world_robot, s.laser, 0.1 * (k + 1));
    planner.compute(leader, &after, 0.1 * (k + 1));
  }
  EXPECT_GE(planner.status().replans, 1u);
  EXPECT_TRUE(planner.status().plan_valid);
  for (const Eigen::Vector2d& p : planner.plan_path_world_m()) {
    EXPECT_FALSE(p.x() > 14.0 && p.x() < 14.6 && p.y() > -1.0 && p.y() < 1.2) << p.transpose();
  }
}

// A scan given again (the leader missed the next one) is not new evidence for the map,
// which has counted it already. A return in a cell adds one and it takes two to block it,
// so one reading changes nothing: nor when its scan comes four times. (Counted each time,
// the return 2 m ahead of the leader, in free space, would block its cell from the second.)
TEST(PlannerReactor, AHeldScanCountsOnceInTheMap) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  LaserScan one_reading;  // one beam, straight ahead, a return at 2 m
  one_reading.ranges_m = {2.0};
  const RobotState leader = at(11.5, 0.5);
  const GlobalObstacleMap& map = planner.global_map();
  const CellIndex at_return = map.geometry().cell_of({13.5, 0.5});
  for (int k = 0; k < 4; ++k) {
    planner.compute(leader, &one_reading, 0.0);
    EXPECT_FALSE(map.blocked(at_return)) << "given " << k + 1 << " times";
  }
  // Two scans, each with the same reading, are two returns.
  one_reading.stamp_s = 0.1;
  planner.compute(leader, &one_reading, 0.1);
  EXPECT_TRUE(map.blocked(at_return));
}

TEST(PlannerReactor, NoProgressForTheStuckTimeStops) {
  Scene s;
  PlannerReactorOptions options;
  options.stuck_time_s = 2.0;
  PlannerReactor planner(s.prior, options, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  const LaserScan scan = s.world.scan(Pose2{}, s.laser, 0.0);
  AttractionStatus last = AttractionStatus::kNoGoal;
  for (int k = 0; k <= 25; ++k) last = planner.compute(at(0.0, 0.0), &scan, 0.1 * k).status;
  EXPECT_EQ(last, AttractionStatus::kStuck);
}

TEST(PlannerReactor, GoalReachedWithinTheTolerance) {
  Scene s;
  PlannerReactor planner(s.prior, PlannerReactorOptions{}, RobotModel{}.footprint);
  planner.set_goal({20.0, 0.0});
  const LaserScan scan = s.world.scan(Pose2{{19.8, 0.1}, 0.0}, s.laser, 0.0);
  const Attraction a = planner.compute(at(19.8, 0.1), &scan, 0.0);
  EXPECT_EQ(a.status, AttractionStatus::kGoalReached);
  EXPECT_FALSE(requires_stop(a.status));
  EXPECT_EQ(a.force_world_N, Eigen::Vector2d::Zero());
}

TEST(PlannerReactor, ControllerBrakesTheLeaderWhenThePlannerStops) {
  const FormationConfig config =
      load_formation_config(std::string(FORMATION_SOURCE_DIR) + "/plugin/config/triangle.yaml");
  FormationController leader(config, config.formation.leader);
  ControlInput input;
  input.team.resize(3);
  for (RobotIndex k = 0; k < 3; ++k) {
    input.team[k] = at(config.shape_offsets_leader_m[k].x(), config.shape_offsets_leader_m[k].y());
  }
  input.own = *input.team[0];
  input.attraction.force_world_N = {15.0, 0.0};
  input.attraction.status = AttractionStatus::kDriving;
  ControlOutput out;
  for (int k = 0; k < 10; ++k) {
    input.now_s = 0.1 * k;
    for (auto& mate : input.team) mate->stamp_s = input.now_s;
    leader.step(input, &out);
  }
  ASSERT_GT(out.command.linear_mps, 0.0);
  input.attraction = Attraction{};
  input.attraction.status = AttractionStatus::kGoalUnreachable;
  for (int k = 10; k < 40; ++k) {
    input.now_s = 0.1 * k;
    for (auto& mate : input.team) mate->stamp_s = input.now_s;
    leader.step(input, &out);
    EXPECT_EQ(out.diagnostics.safe_stop, SafeStopReason::kPlannerStop);
  }
  EXPECT_EQ(out.command.linear_mps, 0.0);
}

}  // namespace
}  // namespace formation

namespace formation {
namespace {

// A one-beam scan from (0, 0) heading +x that returns at `range_m`.
LaserScan beam_ahead(double range_m) {
  LaserScan scan;
  scan.angle_increment_rad = 0.01;
  scan.ranges_m = {range_m};
  return scan;
}

// A wall of the prior map at x = 1.0-1.1 m on 0.05 m cells; returns short of it by `gap_m`.
std::size_t obstacles_after_returns(double gap_m, double tolerance_m) {
  OccupancyGrid prior(GridGeometry{{-1.0, -1.0}, 0.05, 60, 40});
  for (int y = 0; y < 40; ++y) {
    prior.set_occupied({40, y}, true);
    prior.set_occupied({41, y}, true);
  }
  GlobalObstacleMap map(prior, InflationProfile::blocking(0.0), tolerance_m);
  std::vector<CellIndex> flipped;
  for (int k = 0; k < 3; ++k) map.integrate(beam_ahead(1.0 - gap_m), Pose2{}, &flipped);
  return flipped.size();
}

TEST(GlobalObstacleMap, ReturnsNearAPriorWallAreThatWall) {
  // A return in the cell before the wall is the wall, whatever the tolerance.
  EXPECT_EQ(obstacles_after_returns(0.025, 0.0), 0u);
  // Three cells short (0.125 m): a new obstacle with 0.1 m of tolerance, ...
  EXPECT_EQ(obstacles_after_returns(0.125, 0.1), 1u);
  // ... and two cells short (0.075 m) the wall seen a little off.
  EXPECT_EQ(obstacles_after_returns(0.075, 0.1), 0u);
  EXPECT_EQ(obstacles_after_returns(0.075, 0.0), 1u);
}

TEST(GlobalObstacleMap, UsesEachBeamUpToItsRange) {
  // An empty prior map, x from -3 to 2 m on 0.05 m cells; the map takes beams up to 2 m.
  const OccupancyGrid prior(GridGeometry{{-3.0, -1.0}, 0.05, 100, 40});
  GlobalObstacleMap map(prior, InflationProfile::blocking(0.0), 0.0, 2.0);
  const CellIndex target = map.geometry().cell_of({0.52, 0.0});
  const Pose2 far{{-2.0, 0.0}, 0.0}, near{{-1.0, 0.0}, 0.0};
  std::vector<CellIndex> flipped;
  // Returns at x = 0.5 m seen from 2.5 m away add nothing, however often they come ...
  for (int k = 0; k < 5; ++k) map.integrate(beam_ahead(2.5), far, &flipped);
  EXPECT_TRUE(flipped.empty());
  // ... and seen from 1.5 m away make an obstacle after two.
  map.integrate(beam_ahead(1.5), near, &flipped);
  map.integrate(beam_ahead(1.5), near, &flipped);
  ASSERT_EQ(flipped.size(), 1u);
  EXPECT_TRUE(map.blocked(target));
  // A beam with no echo from 2.5 m away stops clearing at 2 m: the obstacle stays; from
  // 1.5 m away it crosses the obstacle's cell and clears it.
  const LaserScan no_echo = beam_ahead(8.0);
  flipped.clear();
  for (int k = 0; k < 5; ++k) map.integrate(no_echo, far, &flipped);
  EXPECT_TRUE(flipped.empty());
  EXPECT_TRUE(map.blocked(target));
  for (int k = 0; k < 5; ++k) map.integrate(no_echo, near, &flipped);
  EXPECT_FALSE(map.blocked(target));
}

}  // namespace
}  // namespace formation
