#pragma once

#include <cmath>

namespace formation {

/// Wraps an angle [rad] into (-pi, pi].
inline double wrap_angle(double angle_rad) {
  // Inside (-pi, pi) the remainder is the angle itself, exactly: skip its cost.
  if (angle_rad > -M_PI && angle_rad < M_PI) return angle_rad;
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);  // in [-pi, pi]
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

/// Degrees to radians, for the boundaries where a file format uses degrees.
inline constexpr double deg_to_rad(double angle_deg) { return angle_deg * M_PI / 180.0; }

/// Radians to degrees, for reports and file formats that use degrees.
inline constexpr double rad_to_deg(double angle_rad) { return angle_rad * 180.0 / M_PI; }

}  // namespace formation
