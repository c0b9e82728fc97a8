#pragma once

#include <cmath>

namespace harness {

/// Footprint of a Pioneer 3-AT, the robot of the paper's experiments [m].
inline constexpr double kPioneer3atLength_m = 0.51;
inline constexpr double kPioneer3atWidth_m = 0.50;

/// Radius of the circle around the footprint: a robot centre farther than this from every
/// wall cannot touch one, whatever its heading [m].
inline double pioneer_3at_circumradius_m() {
  return 0.5 * std::hypot(kPioneer3atLength_m, kPioneer3atWidth_m);
}

/// Mounting of the SICK LMS200 on a Pioneer 3-AT: on the centre line, ahead of the centre [m].
inline constexpr double kPioneer3atLaserForward_m = 0.16;

}  // namespace harness
