#pragma once

#include <random>

#include "harness/sim/fault_model.h"

namespace harness {

/// Draws a run's timing faults (TimingFaults), from its own seeded stream: whether a robot's
/// control cycle runs, how late its command takes effect, whether its scan is held back. A
/// level at zero draws nothing, so a run without timing faults is the run it was before.
class CycleTiming {
 public:
  CycleTiming(const TimingFaults& model, std::mt19937_64 generator) : model_(model), generator_(generator) {}

  /// Whether this cycle of one robot is missed.
  bool misses_cycle() {
    return model_.missed_cycle_probability > 0.0 && uniform_(generator_) < model_.missed_cycle_probability;
  }
  /// How long after its cycle this command takes effect [s].
  double command_delay_s() {
    return model_.delay_s + (model_.jitter_s > 0.0 ? model_.jitter_s * uniform_(generator_) : 0.0);
  }
  /// Whether this cycle's scan of one robot is held back to arrive with the next.
  bool holds_scan_back() {
    return model_.bunched_scan_probability > 0.0 && uniform_(generator_) < model_.bunched_scan_probability;
  }

 private:
  TimingFaults model_;
  std::mt19937_64 generator_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace harness
