#include "harness/run/experiment_runner.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "formation/control/formation_controller.h"
#include "formation/control/straight_line_attraction.h"
#include "formation/planning/planner_reactor.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/seeded_random.h"
#include "harness/verify/collision_world.h"

namespace harness {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from a footprint to a person's cylinder [m], 0 when they touch.
double person_distance_m(const OrientedBox& box, const Eigen::Vector2d& centre, double radius_m) {
  const Eigen::Vector2d local = box.T_world_box.inverse_transform_point(centre);
  const Eigen::Vector2d half(0.5 * box.length_m, 0.5 * box.width_m);
  const Eigen::Vector2d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
  return std::max(0.0, outside.norm() - radius_m);
}

}  // namespace

RunResult run_scenario(const Scenario& scenario, const std::function<void(double)>& progress) {
  const Clock::time_point wall_start = Clock::now();
  // The scenario's control period drives the controllers, whatever the config file says.
  formation::FormationConfig config = scenario.formation;
  config.controller.control_period_s = scenario.control_period_s;
  const formation::FormationSpec& spec = config.formation;
  const std::size_t n = spec.robot_count();
  const formation::RobotIndex leader = spec.leader;

  const GridWorld world(scenario.world_map);
  std::unique_ptr<CollisionWorld> collision;
  if (scenario.verify) collision = std::make_unique<CollisionWorld>(scenario.world_map, 1.0);

  std::vector<DiffDriveRobot> robots;
  std::vector<formation::FormationController> controllers;
  std::vector<SimulatedLaser> lasers;
  std::vector<std::mt19937_64> localisation_generators;
  for (formation::RobotIndex k = 0; k < n; ++k) {
    const formation::Pose2 pose{scenario.T_world_leader_start.transform_point(config.shape_offsets_leader_m[k]),
                                scenario.T_world_leader_start.heading_rad};
    robots.emplace_back(pose, scenario.drive);
    controllers.emplace_back(config, k);
    lasers.emplace_back(scenario.laser, component_generator(scenario.seed, component_id(Component::kLaser, k)));
    localisation_generators.push_back(component_generator(scenario.seed, component_id(Component::kLocalisation, k)));
  }
  Radio radio(n, scenario.radio, component_generator(scenario.seed, component_id(Component::kRadio, 0)));

  std::unique_ptr<formation::LeaderAttraction> attraction;
  formation::PlannerReactor* planner = nullptr;
  if (scenario.leader_planner == LeaderPlanner::kPlannerReactor) {
    auto reactor = std::make_unique<formation::PlannerReactor>(scenario.leader_map.to_occupancy_grid(), config.planner);
    planner = reactor.get();
    attraction = std::move(reactor);
  } else {
    attraction = std::make_unique<formation::StraightLineAttraction>(config.attraction);
  }
  attraction->set_goal(scenario.goal_world_m);

  RunResult result;
  result.scenario = scenario.name;
  result.scenario_file = scenario.source;
  result.map_image = scenario.world_map.image_path;
  result.map_resolution_m = scenario.world_map.geometry.resolution_m;
  result.map_origin_m = scenario.world_map.geometry.origin_world_m;
  result.seed = scenario.seed;
  result.verified = scenario.verify;
  result.min_clearance_m = kInfinity;
  result.min_inter_robot_distance_m = kInfinity;
  for (formation::RobotIndex k = 0; k < n; ++k) {
    RobotFigures figures;
    figures.name = spec.robot_names[k];
    figures.min_clearance_m = kInfinity;
    result.robots.push_back(figures);
  }

  const auto footprint = [&](const formation::Pose2& pose) {
    return OrientedBox{pose, scenario.robot_length_m, scenario.robot_width_m};
  };
  std::vector<formation::ControlOutput> outputs(n);
  std::vector<double> clearance(n, kInfinity);
  // Wall clearance of each robot and distance of each pair at the poses before the current
  // physics step: measured by the step before, they gate the continuous checks without
  // being queried again.
  std::vector<double> wall_clearance(n, kInfinity);
  std::vector<double> pair_distance(n * n, kInfinity);
  if (collision) {
    for (formation::RobotIndex a = 0; a < n; ++a) {
      wall_clearance[a] = collision->clearance_m(footprint(robots[a].pose()));
      for (formation::RobotIndex b = a + 1; b < n; ++b) {
        pair_distance[a * n + b] = CollisionWorld::distance_between(footprint(robots[a].pose()), footprint(robots[b].pose()));
      }
    }
  }
  double formation_error_sum_sq = 0.0;
  const std::size_t steps_per_cycle =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(scenario.control_period_s / scenario.physics_step_s)));
  const std::size_t total_steps = static_cast<std::size_t>(std::ceil(scenario.duration_s / scenario.physics_step_s));
  std::size_t next_progress = 0;
  bool stop = false;

  for (std::size_t step = 0; step <= total_steps && !stop; ++step) {
    const double now = static_cast<double>(step) * scenario.physics_step_s;
    if (progress && step >= next_progress) {
      progress(static_cast<double>(step) / static_cast<double>(total_steps));
      next_progress += std::max<std::size_t>(1, total_steps / 100);
    }

    if (step % steps_per_cycle == 0) {
      // One control cycle: everybody localises and broadcasts, the radio delivers, each
      // robot scans, then each controller decides on what it has.
      const Clock::time_point cycle_start = Clock::now();
      std::vector<formation::RobotState> estimates;
      for (formation::RobotIndex k = 0; k < n; ++k) {
        estimates.push_back(localise(robots[k], now, scenario.localisation, &localisation_generators[k]));
        radio.broadcast(k, estimates[k], now);
      }
      radio.deliver(now);
      std::vector<Eigen::Vector2d> people_now;
      for (const WalkingPerson& person : scenario.people) people_now.push_back(person.position_at(now));
      const double person_radius = scenario.people.empty() ? 0.0 : scenario.people.front().radius_m;
      for (formation::RobotIndex k = 0; k < n; ++k) {
        std::vector<OrientedBox> others;
        for (formation::RobotIndex j = 0; j < n; ++j) {
          if (j != k) others.push_back(footprint(robots[j].pose()));
        }
        const formation::LaserScan scan = lasers[k].scan(robots[k].pose(), now, world, others, people_now, person_radius);
        formation::ControlInput input;
        input.now_s = now;
        input.own = estimates[k];
        input.scan = &scan;
        input.team = radio.received_by(k);
        if (k == leader) {
          input.attraction = attraction->compute(estimates[k], &scan, now);
          result.leader_status = input.attraction.status;
        }
        controllers[k].step(input, &outputs[k]);
        robots[k].command(outputs[k].command);
      }
      result.max_control_cycle_compute_s = std::max(
          result.max_control_cycle_compute_s, std::chrono::duration<double>(Clock::now() - cycle_start).count());
      ++result.control_cycles;

      // Record, and the formation's shape against the rest shape around the leader.
      const formation::Pose2& T_world_leader = robots[leader].pose();
      double error_sq = 0.0;
      for (formation::RobotIndex k = 0; k < n; ++k) {
        const formation::Pose2& pose = robots[k].pose();
        result.trajectory.push_back({now, k, pose, outputs[k].command, robots[k].velocity(), clearance[k]});
        error_sq += (pose.translation_m - T_world_leader.transform_point(config.shape_offsets_leader_m[k])).squaredNorm();
      }
      result.formation_error_final_m = std::sqrt(error_sq / static_cast<double>(n));
      formation_error_sum_sq += error_sq / static_cast<double>(n);

      if (result.leader_status == formation::AttractionStatus::kGoalReached) {
        result.goal_reached = true;
        result.time_to_goal_s = now;
        stop = true;
      } else if (formation::requires_stop(result.leader_status)) {
        stop = true;
      }
      if (stop) break;
    }

    // Physics, then verification of the motion just made.
    std::vector<formation::Pose2> before;
    for (DiffDriveRobot& robot : robots) before.push_back(robot.pose());
    for (DiffDriveRobot& robot : robots) robot.step(scenario.physics_step_s);
    ++result.physics_steps;
    const double after_time = now + scenario.physics_step_s;
    std::vector<Eigen::Vector2d> people_after;
    for (const WalkingPerson& person : scenario.people) people_after.push_back(person.position_at(after_time));
    for (formation::RobotIndex k = 0; k < n; ++k) {
      RobotFigures& figures = result.robots[k];
      const formation::Pose2& pose = robots[k].pose();
      figures.path_length_m += (pose.translation_m - before[k].translation_m).norm();
      figures.max_v_mps = std::max(figures.max_v_mps, std::abs(robots[k].velocity().linear_mps));
      figures.max_w_radps = std::max(figures.max_w_radps, std::abs(robots[k].velocity().angular_radps));
      if (!collision) continue;
      const OrientedBox box = footprint(pose);
      const double walls = collision->clearance_m(box);
      double nearest = walls;
      for (std::size_t p = 0; p < people_after.size(); ++p) {
        nearest = std::min(nearest, person_distance_m(box, people_after[p], scenario.people[p].radius_m));
      }
      clearance[k] = nearest;
      figures.min_clearance_m = std::min(figures.min_clearance_m, nearest);
      if (nearest < result.min_clearance_m) {
        result.min_clearance_m = nearest;
        result.min_clearance_where_m = pose.translation_m;
        result.min_clearance_time_s = after_time;
        result.min_clearance_robot = spec.robot_names[k];
      }
      // The continuous check, only where the clearance does not already prove the motion
      // clear of the walls.
      bool hit = nearest <= 0.0;
      if (!hit && wall_clearance[k] <= sweep_reach_m(footprint(before[k]), pose)) {
        hit = collision->sweep(footprint(before[k]), pose).collides;
      }
      wall_clearance[k] = walls;
      if (hit && result.collision_free) {
        result.collision_free = false;
        result.collision_description = "robot '" + spec.robot_names[k] + "' touched a wall or person at t = " +
                                       std::to_string(after_time) + " s";
        stop = true;
      }
    }
    if (collision) {
      for (formation::RobotIndex a = 0; a < n; ++a) {
        for (formation::RobotIndex b = a + 1; b < n; ++b) {
          const double d = CollisionWorld::distance_between(footprint(robots[a].pose()), footprint(robots[b].pose()));
          result.min_inter_robot_distance_m = std::min(result.min_inter_robot_distance_m, d);
          const double reach = sweep_reach_m(footprint(before[a]), robots[a].pose()) +
                               sweep_reach_m(footprint(before[b]), robots[b].pose());
          bool hit = d <= 0.0;
          if (!hit && pair_distance[a * n + b] <= reach) {
            hit = CollisionWorld::sweep_pair(footprint(before[a]), robots[a].pose(), footprint(before[b]),
                                             robots[b].pose())
                      .collides;
          }
          pair_distance[a * n + b] = d;
          if (hit && result.collision_free) {
            result.collision_free = false;
            result.collision_description = "robots '" + spec.robot_names[a] + "' and '" + spec.robot_names[b] +
                                           "' touched at t = " + std::to_string(after_time) + " s";
            stop = true;
          }
        }
      }
    }
    result.sim_time_s = after_time;
  }

  // A run that stopped between control cycles (at a contact) records where it stopped, so
  // the recording ends on the poses that touched.
  if (!result.trajectory.empty() && result.trajectory.back().time_s < result.sim_time_s - 1e-9) {
    for (formation::RobotIndex k = 0; k < n; ++k) {
      result.trajectory.push_back(
          {result.sim_time_s, k, robots[k].pose(), robots[k].last_command(), robots[k].velocity(), clearance[k]});
    }
  }
  if (planner) result.replans = planner->status().replans;
  if (result.control_cycles > 0) {
    result.formation_error_rms_m = std::sqrt(formation_error_sum_sq / static_cast<double>(result.control_cycles));
  }
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  result.real_time_factor = result.wall_time_s > 0.0 ? result.sim_time_s / result.wall_time_s : 0.0;
  if (progress) progress(1.0);
  return result;
}

}  // namespace harness
