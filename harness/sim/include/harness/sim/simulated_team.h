#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/common/robot_state.h"
#include "harness/sim/diff_drive_robot.h"
#include "harness/sim/grid_world.h"
#include "harness/sim/odometry.h"
#include "harness/sim/oriented_box.h"
#include "harness/sim/radio.h"
#include "harness/sim/simulated_laser.h"

namespace harness {

/// How every robot of a team is simulated.
struct TeamModels {
  /// Every robot's body, wheels and limits: the formation config's (RobotModel).
  formation::RobotModel robot;
  LaserModel laser;
  LocalisationModel localisation;
  OdometryModel odometry;
  RadioModel radio;
};

/// The simulated robots of one run: bodies, lasers, odometry, localisation and the radio
/// between them, each component with its own generator from the run's seed. One control cycle is
/// localise_and_exchange(), then scan() and command() per robot; between cycles,
/// physics_step(). The harness's runner and the simulator benchmark both drive it.
class SimulatedTeam {
 public:
  /// Robot k starts at `T_world_robot_start[k]`.
  SimulatedTeam(const std::vector<formation::Pose2>& T_world_robot_start, const TeamModels& models, std::uint64_t seed);

  std::size_t size() const { return robots_.size(); }
  const DiffDriveRobot& robot(formation::RobotIndex k) const { return robots_[k]; }
  /// Robot k's footprint where it is now.
  OrientedBox footprint(formation::RobotIndex k) const { return footprint_at(robots_[k].pose()); }
  OrientedBox footprint_at(const formation::Pose2& T_world_robot) const {
    return place(models_.robot.footprint, T_world_robot);
  }

  /// Every robot localises at `now_s` [s] and broadcasts its estimate, after `adjust` (may
  /// be empty) has changed it (a fault such as drift); then the radio delivers what has
  /// arrived by `now_s`. Returns the estimates, by robot.
  const std::vector<formation::RobotState>& localise_and_exchange(
      double now_s, const std::function<void(formation::RobotIndex, formation::RobotState*)>& adjust = {});
  /// Robot k's pose in its odometry frame now [m, rad], or nullopt when the robots have no
  /// odometry (OdometryModel::enabled).
  std::optional<formation::Pose2> odometry(formation::RobotIndex k) const {
    if (odometry_.empty()) return std::nullopt;
    return odometry_[k].T_odom_robot();
  }
  /// The teammates' states robot k has received so far (see Radio::received_by).
  const std::vector<std::optional<formation::RobotState>>& received_by(formation::RobotIndex k) const {
    return radio_.received_by(k);
  }

  /// Robot k's laser scan at `now_s` of the walls, the other robots where they are now, and
  /// the people at `people_centres` (cylinders of `person_radius_m`).
  formation::LaserScan scan(formation::RobotIndex k, double now_s, const GridWorld& world,
                            const std::vector<Eigen::Vector2d>& people_centres, double person_radius_m);

  /// Robot k holds `command` until the next one.
  void command(formation::RobotIndex k, const formation::VelocityCommand& command) { robots_[k].command(command); }

  /// Robot k's motors fail for good (see DiffDriveRobot::fail_motors).
  void fail_motors(formation::RobotIndex k) { robots_[k].fail_motors(); }
  /// Robot k's radio goes silent, or speaks again (see Radio::set_silent).
  void set_radio_silent(formation::RobotIndex k, bool silent) { radio_.set_silent(k, silent); }

  /// Advances every robot by `dt_s` [s].
  void physics_step(double dt_s);

 private:
  TeamModels models_;
  std::vector<DiffDriveRobot> robots_;
  std::vector<SimulatedLaser> lasers_;
  std::vector<std::mt19937_64> localisation_generators_;
  std::vector<Odometry> odometry_;  // by robot; empty without odometry
  Radio radio_;
  std::vector<formation::RobotState> estimates_;
  std::vector<OrientedBox> bodies_;  // footprints since the last physics step
  bool bodies_current_ = false;
};

}  // namespace harness
