#pragma once

namespace harness {

/// Mounting of the SICK LMS200 on a Pioneer 3-AT: on the centre line, ahead of the centre
/// [m]. (The robot's own size and limits are formation::RobotModel's.)
inline constexpr double kPioneer3atLaserForward_m = 0.16;

}  // namespace harness
