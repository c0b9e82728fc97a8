#pragma once

#include "formation/common/pose2.h"
#include "formation/common/velocity_command.h"

namespace harness {

/// Pose of a differential-drive robot after driving at constant (v, w) for `dt_s` [s]
/// from `T_world_robot`: the exact arc (a straight line when w = 0), no Euler error.
formation::Pose2 integrate_unicycle(const formation::Pose2& T_world_robot,
                                    const formation::VelocityCommand& velocity, double dt_s);

}  // namespace harness
