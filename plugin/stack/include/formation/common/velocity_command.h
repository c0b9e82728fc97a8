#pragma once

namespace formation {

/// A differential-drive velocity: forward speed along the body x axis [m/s] and yaw rate,
/// counter-clockwise positive [rad/s]. Used for commands and for the motion generator's state.
struct VelocityCommand {
  double linear_mps = 0.0;
  double angular_radps = 0.0;
};

}  // namespace formation
