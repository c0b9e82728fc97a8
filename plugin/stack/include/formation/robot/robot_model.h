#pragma once

#include "formation/motion/motion_model.h"
#include "formation/robot/footprint.h"

namespace formation {

/// One robot of the formation as every part of the project sees it: the controller's
/// safety governor and motion generator, the harness's simulated robot and its FCL
/// verifier, and the Player driver. Built once, from the formation config's `robot`
/// section (plugin/config/README.md); the defaults are a Pioneer 3-AT's.
struct RobotModel {
  /// The body, centred on the robot's origin [m]: a Pioneer 3-AT is 0.51 m x 0.50 m.
  Footprint footprint{0.51, 0.50};
  /// The wheels follow a commanded speed as a first-order lag with this time constant
  /// [s], >= 0. The simulator applies it; the governor's turn limit allows for it.
  double actuator_time_constant_s = 0.15;
  /// The longest a command takes, from the control cycle that computed it, to reach the
  /// motors [s], >= 0: the computer's and the link's latency. The governor's limits allow
  /// for it, as the previous command drives on meanwhile.
  double command_latency_s = 0.0;
  /// Mass, wheel geometry and friction of the motion generator's model (eq. 10-11).
  MotionModelParameters dynamics;
  /// Speeds, accelerations and the dead band.
  MotionLimits limits;
};

}  // namespace formation
