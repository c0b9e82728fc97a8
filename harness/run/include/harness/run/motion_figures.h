#pragma once

#include <vector>

#include "harness/run/run_result.h"

namespace harness {

/// Per robot, how often it reversed its turning direction per minute of simulated time
/// [1/min]: sign changes of its actual turn rate between consecutive records of the
/// trajectory, skipping rates within `deadband_radps` (noise, not turning). The measure of
/// smooth motion the paper's observations, sweeps and the suite all print.
std::vector<double> turn_reversals_per_minute(const RunResult& result, std::size_t robots, double deadband_radps);

/// Mean true speed over every robot and record [m/s], and the fraction of records in which a
/// robot stood (commanded (0, 0) and moving slower than 5 mm/s).
struct MotionShare {
  double mean_speed_mps = 0.0;
  double still_fraction = 0.0;
};
MotionShare motion_share(const RunResult& result);

}  // namespace harness
