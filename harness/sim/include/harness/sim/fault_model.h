#pragma once

#include <limits>
#include <optional>
#include <string>

namespace harness {

/// A robot that stops dead (its motors ignore every command and it brakes to rest at its
/// limits) or disappears from the team (it stops dead and its radio goes silent for good;
/// its body stays where it stopped, an obstacle like any other) at a time.
struct RobotFailure {
  enum class Kind { kMotorFailure, kDisappears };
  Kind kind = Kind::kMotorFailure;
  std::string robot;       ///< a robot of the formation
  double at_s = 0.0;       ///< >= 0
};

/// One robot's radio is silent (sends nothing, receives nothing) for a while.
struct RadioBlackout {
  std::string robot;
  double from_s = 0.0;      ///< >= 0
  double duration_s = 0.0;  ///< > 0
};

/// Faults of a robot's computer, each drawn per robot and control cycle: the command
/// applied late, cycles missed, scans arriving late and then together.
struct TimingFaults {
  /// The command of a cycle takes effect this long after the cycle [s], >= 0 ...
  double delay_s = 0.0;
  /// ... plus a uniform draw in [0, jitter_s] [s], >= 0.
  double jitter_s = 0.0;
  /// Probability that a robot's cycle does not run: its last command stays on, in [0, 1].
  double missed_cycle_probability = 0.0;
  /// Probability that a robot's scan of a cycle is held back and arrives with the next
  /// one (the robot then takes the newer), in [0, 1].
  double bunched_scan_probability = 0.0;
};

/// The faults a run injects beyond the sensor, localisation and radio noise of the
/// scenario's models (laser noise, radio latency and loss are those models' levels). Every
/// draw comes from the run's seed. Defaults inject nothing. Documented in harness/README.md,
/// "Fault options and sweep".
struct FaultModel {
  /// Probability that a robot's scan of a control cycle is lost, in [0, 1].
  double scan_drop_probability = 0.0;
  /// Probability that one beam reads a spurious short range (uniform between 0 and the
  /// true range), in [0, 1].
  double spurious_reading_probability = 0.0;
  /// Localisation drift: each robot's estimate carries an offset that walks randomly by
  /// this much per square root of a second [m/sqrt(s)], >= 0.
  double localisation_drift_m_per_sqrt_s = 0.0;
  std::optional<RadioBlackout> radio_blackout;
  std::optional<RobotFailure> robot_failure;
  TimingFaults timing;
};

}  // namespace harness
