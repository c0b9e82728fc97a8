// formation-demo: the formation stack's controller in its ideal loop. Three robots in a
// triangle 1.8 m wide drive down a 4 m corridor that narrows to 1.6 m (--narrow-width), so the
// followers must close up to pass and spread out again behind it. Prints progress and a
// summary; optionally writes the trajectory as CSV.
//
// Exit status: 0 goal reached with every robot centre farther than the footprint's
// circumradius from every wall, 1 otherwise, 2 bad input.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>

#include "formation/config/load_formation_config.h"
#include "harness/sim/kinematic_formation_run.h"
#include "harness/sim/narrowing_corridor.h"
#include "harness/sim/pioneer_3at.h"


int main(int argc, char** argv) {
  CLI::App app{"Drive a three-robot formation through a corridor narrower than itself, with the "
               "formation stack's controller on ideal kinematics."};
  std::string config_path = "plugin/config/triangle.yaml";
  std::string csv_path;
  double narrow_width_m = 1.6;
  double max_time_s = 120.0;
  app.add_option("--config", config_path, "formation config (YAML)")->capture_default_str();
  app.add_option("--narrow-width", narrow_width_m, "width of the narrow part [m]")->capture_default_str()->check(CLI::Range(0.8, 3.9));
  app.add_option("--max-time", max_time_s, "simulated time limit [s]")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--trajectory", csv_path, "write time,robot,x,y,theta,v,w,clearance as CSV here");
  CLI11_PARSE(app, argc, argv);

  formation::FormationConfig config;
  try {
    config = formation::load_formation_config(config_path);
    if (config.shape_offsets_leader_m.empty()) {
      throw formation::ConfigError(config_path, "formation.shape", "the demo places robots by the shape; give one");
    }
  } catch (const formation::ConfigError& error) {
    std::cerr << "formation-demo: " << error.what() << "\n";
    return 2;
  }

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "formation-demo: cannot write " << csv_path << "\n";
      return 2;
    }
    csv.precision(10);
    csv << "time_s,robot,x_m,y_m,theta_rad,v_mps,w_radps,clearance_m\n";
  }

  harness::LaserSpec laser;  // SICK LMS200: 181 beams over 180 degrees, 8 m
  laser.T_robot_sensor.translation_m = {harness::kPioneer3atLaserForward_m, 0.0};
  harness::NarrowingCorridor corridor;
  corridor.narrow_width_m = narrow_width_m;
  const Eigen::Vector2d goal(25.0, 0.0);
  harness::KinematicFormationRun run(config, corridor.world(), laser, formation::Pose2{}, goal);
  const double circumradius_m = harness::pioneer_3at_circumradius_m();
  const auto& names = config.formation.robot_names;

  std::printf("formation-demo: %zu robots, corridor narrowing to %.2f m, goal (%.1f, %.1f)\n",
              names.size(), narrow_width_m, goal.x(), goal.y());
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double max_error_m = 0.0;
  double next_report_s = 0.0;
  while (run.now_s() < max_time_s && run.leader_status() != formation::AttractionStatus::kGoalReached) {
    run.step();
    const double error_m = run.formation_error_m();
    max_error_m = std::max(max_error_m, error_m);
    for (formation::RobotIndex k = 0; k < names.size(); ++k) {
      const formation::RobotState& s = run.states()[k];
      const double clearance = run.world().clearance_m(s.T_world_robot.translation_m);
      min_clearance_m = std::min(min_clearance_m, clearance);
      if (csv) {
        csv << run.now_s() << ',' << names[k] << ',' << s.T_world_robot.translation_m.x() << ','
            << s.T_world_robot.translation_m.y() << ',' << s.T_world_robot.heading_rad << ','
            << s.linear_velocity_mps << ',' << s.angular_velocity_radps << ',' << clearance << '\n';
      }
    }
    if (run.now_s() >= next_report_s) {
      const auto& leader = run.states()[config.formation.leader].T_world_robot.translation_m;
      std::printf("  t=%5.1f s  leader (%5.2f, %5.2f)  formation error %.3f m\n", run.now_s(),
                  leader.x(), leader.y(), error_m);
      next_report_s += 5.0;
    }
  }

  const bool reached = run.leader_status() == formation::AttractionStatus::kGoalReached;
  const bool clear = min_clearance_m > circumradius_m;
  std::printf("goal reached: %s after %.1f s\n", reached ? "yes" : "no", run.now_s());
  std::printf("min centre-to-wall clearance: %.3f m (footprint circumradius %.3f m): %s\n",
              min_clearance_m, circumradius_m, clear ? "clear" : "CONTACT");
  std::printf("formation error: max %.3f m, final %.3f m\n", max_error_m, run.formation_error_m());
  return reached && clear ? 0 : 1;
}
