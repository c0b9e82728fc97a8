#include "harness/run/experiment_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>

#include "formation/control/robot_cycle.h"
#include "formation/control/straight_line_attraction.h"
#include "formation/planning/planner_reactor.h"
#include "harness/run/motion_verifier.h"
#include "harness/sim/cycle_timing.h"
#include "harness/sim/fault_injector.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/seeded_random.h"
#include "harness/sim/simulated_team.h"

namespace harness {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

RobotCycleRecord cycle_record(double now_s, formation::RobotIndex robot, const formation::ControlDiagnostics& diag) {
  RobotCycleRecord r;
  r.time_s = now_s;
  r.robot = robot;
  r.safe_stop = diag.safe_stop;
  r.giving_way = diag.giving_way;
  r.stall_relief = diag.stall_relief;
  r.turning_round = diag.turning_round;
  r.structure_world_N = diag.structure.total_world_N;
  r.environment_world_N = diag.environment_world_N;
  r.attraction_world_N = diag.is_leader ? diag.attraction.force_world_N : Eigen::Vector2d::Zero();
  r.total_world_N = diag.total_world_N;
  r.free_distance_ahead_m = diag.free_distance_ahead_m;
  r.free_turn_left_rad = diag.free_turn_left_rad;
  r.free_turn_right_rad = diag.free_turn_right_rad;
  r.sweep_limited = diag.sweep_limited;
  r.returns_robot_m = diag.scan.kept.points_robot_m;
  r.segments_robot_m = diag.scan.segments_robot;
  return r;
}

}  // namespace

RunOutcome classify(const RunResult& result) {
  if (result.verified && !result.collision_free) return RunOutcome::kCollision;
  if (result.goal_reached) return RunOutcome::kSuccess;
  if (formation::requires_stop(result.leader_status)) return RunOutcome::kGracefulStop;
  return RunOutcome::kTimeout;
}

const char* to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kSuccess: return "success";
    case RunOutcome::kGracefulStop: return "graceful_stop";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kCollision: return "collision";
  }
  return "unknown";
}

std::string outcome_detail(const RunResult& result) {
  if (result.outcome == RunOutcome::kCollision) return result.collision_description;
  std::string detail = formation::to_string(result.leader_status);
  if (result.leader_blockage) detail += ": " + formation::describe(*result.leader_blockage);
  return detail;
}

RunResult run_scenario(const Scenario& scenario, const std::function<void(double)>& progress) {
  const Clock::time_point wall_start = Clock::now();
  // The scenario's control period drives the controllers, whatever the config file says.
  formation::FormationConfig config = scenario.formation;
  config.controller.control_period_s = scenario.control_period_s;
  const formation::FormationSpec& spec = config.formation;
  const std::size_t n = spec.robot_count();
  const formation::RobotIndex leader = spec.leader;

  const GridWorld world(scenario.world_map);
  // The leader's G_L: the planner-reactor on its prior map, or the straight line.
  std::unique_ptr<formation::LeaderAttraction> attraction;
  if (scenario.leader_planner == LeaderPlanner::kPlannerReactor) {
    attraction = std::make_unique<formation::PlannerReactor>(scenario.leader_map.to_occupancy_grid(), config.planner,
                                                             config.robot.footprint);
  } else {
    attraction = std::make_unique<formation::StraightLineAttraction>(config.attraction);
  }
  attraction->set_goal(scenario.goal_world_m);
  std::vector<formation::Pose2> starts;
  std::vector<formation::RobotCycle> cycles;
  cycles.reserve(n);
  for (formation::RobotIndex k = 0; k < n; ++k) {
    starts.push_back({scenario.T_world_leader_start.transform_point(config.shape_offsets_leader_m[k]),
                      scenario.T_world_leader_start.heading_rad});
    cycles.emplace_back(config, k, k == leader ? std::move(attraction) : nullptr);
  }
  formation::RobotCycle& leader_cycle = cycles[leader];
  TeamModels models;
  models.robot = config.robot;
  models.laser = scenario.laser;
  models.localisation = scenario.localisation;
  models.odometry = scenario.odometry;
  models.radio = scenario.radio;
  SimulatedTeam team(starts, models, scenario.seed);
  FaultInjector faults(scenario.faults, n, component_generator(scenario.seed, component_id(Component::kFaults, 0)));
  const auto index_of = [&](const std::string& name) {
    return static_cast<formation::RobotIndex>(
        std::find(spec.robot_names.begin(), spec.robot_names.end(), name) - spec.robot_names.begin());
  };
  const std::optional<RadioBlackout>& blackout = scenario.faults.radio_blackout;
  const std::optional<RobotFailure>& failure = scenario.faults.robot_failure;
  bool failure_done = false;
  std::vector<std::optional<formation::LaserScan>> delivered_scans(n);
  // Timing faults: scans held back to arrive with the next, and commands waiting to take effect.
  CycleTiming timing(scenario.faults.timing, component_generator(scenario.seed, component_id(Component::kTiming, 0)));
  std::vector<std::optional<formation::LaserScan>> held_back_scans(n);
  struct PendingCommand {
    double at_s;
    formation::VelocityCommand command;
  };
  std::vector<std::deque<PendingCommand>> pending_commands(n);

  std::vector<OrientedBox> footprints;
  for (formation::RobotIndex k = 0; k < n; ++k) footprints.push_back(team.footprint(k));
  std::unique_ptr<MotionVerifier> verifier;
  if (scenario.verify) {
    verifier = std::make_unique<MotionVerifier>(
        scenario.world_map, footprints, spec.robot_names,
        scenario.verify_exhaustively ? MotionVerifier::Checking::kExhaustive : MotionVerifier::Checking::kBounded);
  }

  RunResult result;
  result.scenario = scenario.name;
  result.scenario_file = scenario.source;
  result.map_image = scenario.world_map.image_path;
  result.map_resolution_m = scenario.world_map.geometry.resolution_m;
  result.map_origin_m = scenario.world_map.geometry.origin_world_m;
  result.seed = scenario.seed;
  result.verified = scenario.verify;
  result.verified_exhaustively = scenario.verify && scenario.verify_exhaustively;
  result.min_clearance_m = kInfinity;
  result.min_inter_robot_distance_m = kInfinity;
  for (formation::RobotIndex k = 0; k < n; ++k) {
    RobotFigures figures;
    figures.name = spec.robot_names[k];
    figures.min_clearance_m = kInfinity;
    result.robots.push_back(figures);
  }

  formation::ControlInput input;
  std::vector<OrientedBox> before(n);
  std::vector<Eigen::Vector2d> people_now;
  const double person_radius = scenario.people.empty() ? 0.0 : scenario.people.front().radius_m;
  double formation_error_sum_sq = 0.0;
  const std::size_t steps_per_cycle =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(scenario.control_period_s / scenario.physics_step_s)));
  const std::size_t total_steps = static_cast<std::size_t>(std::ceil(scenario.duration_s / scenario.physics_step_s));
  std::size_t next_progress = 0;
  bool stop = false;
  // Where the leader believed it was at its last cycle: where its planner planned from.
  Eigen::Vector2d leader_estimate_m = scenario.T_world_leader_start.translation_m;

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
      if (blackout) {
        team.set_radio_silent(index_of(blackout->robot),
                              now >= blackout->from_s && now < blackout->from_s + blackout->duration_s);
      }
      if (failure && !failure_done && now >= failure->at_s) {
        failure_done = true;
        team.fail_motors(index_of(failure->robot));
      }
      // A robot that has disappeared stays silent, whatever a blackout says.
      if (failure_done && failure->kind == RobotFailure::Kind::kDisappears) team.set_radio_silent(index_of(failure->robot), true);
      const std::vector<formation::RobotState>& estimates = team.localise_and_exchange(
          now, [&](formation::RobotIndex k, formation::RobotState* estimate) {
            faults.drift(k, scenario.control_period_s, estimate);
          });
      people_now.clear();
      for (const WalkingPerson& person : scenario.people) people_now.push_back(person.position_at(now));
      if (scenario.record_diagnostics && !people_now.empty()) result.people.push_back({now, people_now});
      for (formation::RobotIndex k = 0; k < n; ++k) {
        formation::LaserScan scan = team.scan(k, now, world, people_now, person_radius);
        faults.add_spurious_readings(&scan);
        // A lost scan leaves the robot with the last one it received; one held back arrives
        // with the next, and the robot takes the newer.
        if (!faults.drop_scan()) held_back_scans[k] = std::move(scan);
        if (held_back_scans[k] && !timing.holds_scan_back()) {
          delivered_scans[k] = std::move(held_back_scans[k]);
          held_back_scans[k].reset();
        }
        // A missed cycle: the controller does not run, and the robot's last command stays on.
        if (timing.misses_cycle()) continue;
        input.now_s = now;
        input.own = estimates[k];
        if (k == leader) leader_estimate_m = estimates[k].T_world_robot.translation_m;
        input.T_odom_robot = team.odometry(k);
        input.scan = delivered_scans[k] ? &*delivered_scans[k] : nullptr;
        input.team = team.received_by(k);
        const formation::ControlOutput& output = cycles[k].step(&input);
        if (scenario.record_diagnostics) result.robot_cycles.push_back(cycle_record(now, k, output.diagnostics));
        const formation::VelocityCommand& command = output.command;
        const double delay_s = timing.command_delay_s();
        if (delay_s > 0.0) {
          pending_commands[k].push_back({now + delay_s, command});
        } else {
          team.command(k, command);
        }
      }
      result.leader_status = leader_cycle.attraction_status();
      result.max_control_cycle_compute_s = std::max(
          result.max_control_cycle_compute_s, std::chrono::duration<double>(Clock::now() - cycle_start).count());
      ++result.control_cycles;

      // Record, and the formation's shape against the rest shape around the leader.
      const formation::Pose2& T_world_leader = team.robot(leader).pose();
      double error_sq = 0.0;
      for (formation::RobotIndex k = 0; k < n; ++k) {
        const DiffDriveRobot& robot = team.robot(k);
        const double clearance = verifier ? verifier->last_clearance_m(k) : kInfinity;
        const formation::ControlOutput& output = cycles[k].output();
        const formation::ControlDiagnostics& diag = output.diagnostics;
        result.trajectory.push_back({now, k, robot.pose(), output.command, robot.velocity(), clearance,
                                     diag.total_world_N.norm(), diag.motion.in_deadband});
        error_sq +=
            (robot.pose().translation_m - T_world_leader.transform_point(config.shape_offsets_leader_m[k])).squaredNorm();
      }
      result.formation_error_final_m = std::sqrt(error_sq / static_cast<double>(n));
      formation_error_sum_sq += error_sq / static_cast<double>(n);
      result.cycles.push_back({now, result.formation_error_final_m});
      if (const std::optional<formation::PlanView> plan = leader_cycle.plan()) {
        const bool first_plan = result.plans.empty() && plan->valid;
        if (first_plan || (!result.plans.empty() && plan->replans != result.plans.back().replans)) {
          result.plans.push_back({now, plan->replans, leader_cycle.plan_path_world_m()});
        }
      }

      if (result.leader_status == formation::AttractionStatus::kGoalReached) {
        result.goal_reached = true;
        result.time_to_goal_s = now;
        stop = true;
      } else if (formation::requires_stop(result.leader_status) &&
                 result.leader_status != formation::AttractionStatus::kNoScan) {
        // The planner's verdicts end the run. A missing scan does not: the leader brakes
        // and waits, and a lost scan or two must not end a run that would go on.
        stop = true;
      }
      if (stop) break;
    }

    // Commands that were computed late take effect now.
    for (formation::RobotIndex k = 0; k < n; ++k) {
      while (!pending_commands[k].empty() && pending_commands[k].front().at_s <= now + 1e-9) {
        team.command(k, pending_commands[k].front().command);
        pending_commands[k].pop_front();
      }
    }
    // Physics, then verification of the motion just made.
    for (formation::RobotIndex k = 0; k < n; ++k) before[k] = team.footprint(k);
    team.physics_step(scenario.physics_step_s);
    ++result.physics_steps;
    const double after_time = now + scenario.physics_step_s;
    for (formation::RobotIndex k = 0; k < n; ++k) {
      RobotFigures& figures = result.robots[k];
      const DiffDriveRobot& robot = team.robot(k);
      footprints[k] = team.footprint(k);
      figures.path_length_m += (robot.pose().translation_m - before[k].T_world_box.translation_m).norm();
      figures.max_v_mps = std::max(figures.max_v_mps, std::abs(robot.velocity().linear_mps));
      figures.max_w_radps = std::max(figures.max_w_radps, std::abs(robot.velocity().angular_radps));
    }
    if (verifier) {
      // The step that ends at a control cycle, and the run's last step, measure every
      // clearance exactly: the recording shows them.
      const bool recorded_next = (step + 1) % steps_per_cycle == 0 || step == total_steps;
      verifier->check_step(before, footprints, after_time, scenario.people, recorded_next, &result);
      if (!result.collision_free) stop = true;
    }
    result.sim_time_s = after_time;
  }

  // A run that stopped between control cycles (at a contact) records where it stopped, so
  // the recording ends on the poses that touched.
  if (!result.trajectory.empty() && result.trajectory.back().time_s < result.sim_time_s - 1e-9) {
    for (formation::RobotIndex k = 0; k < n; ++k) {
      const DiffDriveRobot& robot = team.robot(k);
      const double clearance = verifier ? verifier->last_clearance_m(k) : kInfinity;
      result.trajectory.push_back({result.sim_time_s, k, robot.pose(), robot.last_command(), robot.velocity(), clearance,
                                   cycles[k].output().diagnostics.total_world_N.norm(),
                                   cycles[k].output().diagnostics.motion.in_deadband});
    }
  }
  if (const std::optional<formation::PlanView> plan = leader_cycle.plan()) result.replans = plan->replans;
  if (result.leader_status == formation::AttractionStatus::kGoalUnreachable ||
      result.leader_status == formation::AttractionStatus::kStuck) {
    result.leader_blockage = leader_cycle.attraction()->diagnose_blockage(leader_estimate_m);
  }
  if (result.control_cycles > 0) {
    result.formation_error_rms_m = std::sqrt(formation_error_sum_sq / static_cast<double>(result.control_cycles));
  }
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  result.real_time_factor = result.wall_time_s > 0.0 ? result.sim_time_s / result.wall_time_s : 0.0;
  result.outcome = classify(result);
  if (progress) progress(1.0);
  return result;
}

}  // namespace harness
