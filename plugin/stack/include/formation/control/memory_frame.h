#pragma once

#include "formation/common/pose2.h"
#include "formation/control/control_input.h"
#include "formation/motion/motion_model.h"

namespace formation {

/// The fixed frame a robot's short memories (remembered returns, its own track, where a
/// held scan was first seen) are kept in: its odometry when the input has a finite one, so
/// that the localisation's noise does not move remembered walls from cycle to cycle, else
/// its localisation's world frame.
///
/// A change of frame, or a jump in it faster than the robot can drive (an odometry reset,
/// a relocalisation), means what is remembered would be placed wrongly: the caller forgets
/// it. A jump is a move beyond the robot's top speeds over the time since the last update
/// plus 0.25 m or 20 degrees, well above a localisation's noise and well below a reset's.
class MemoryFrame {
 public:
  struct Update {
    Pose2 T_memory_robot;    ///< the robot's pose in the memory's frame now (m, rad)
    double stamp_s = 0.0;    ///< when that pose was measured (the scans' clock) [s]
    bool forget = false;     ///< the frame changed or jumped: forget what it holds
    bool odometry = false;   ///< the frame is the odometry's
  };

  /// The robot's pose in the memory's frame at input.now_s, `limits` bounding how fast it
  /// can have moved since the last update.
  Update update(const ControlInput& input, const MotionLimits& limits);

 private:
  enum class Source { kNone, kOdometry, kWorld };
  Source source_ = Source::kNone;
  Pose2 T_memory_robot_last_;
  double last_s_ = 0.0;
};

}  // namespace formation
