#pragma once

#include <string>

#include "harness/scenario/scenario.h"

namespace harness {

/// The verdict of re-checking a recorded run.
struct RecordingVerdict {
  bool collision_free = true;
  std::string first_contact;  ///< what touched what, and when, if anything did
  double min_clearance_m = 0.0;
  double min_inter_robot_distance_m = 0.0;
  std::size_t samples = 0;
};

/// Re-checks `trajectory_csv` (written by write_trajectory_csv) against `scenario`'s map
/// and footprints, independently of the simulation that produced it: every recorded pose's
/// clearance to the walls and to the other robots, and a continuous check of each robot's
/// motion between consecutive records (the arc of one control period taken as a straight
/// line, a millimetre's difference at a Pioneer's speeds) and of every pair's. People are
/// not recorded and not re-checked. Throws formation::ConfigError naming the file, line
/// and column of anything malformed.
RecordingVerdict verify_recording(const Scenario& scenario, const std::string& trajectory_csv);

}  // namespace harness
