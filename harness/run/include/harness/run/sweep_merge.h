#pragma once

#include <string>
#include <vector>

#include "harness/run/sweep.h"

namespace harness {

/// A sweep's directory read back: its header and its runs, in seed order.
struct SweepOutput {
  std::string dir;
  SweepHeader header;
  SweepResult result;
};

/// Reads the summary.json and runs.csv that write_sweep_summary wrote into `dir`. Throws
/// formation::ConfigError naming the file, the field or line, and the value when either is
/// missing or malformed.
SweepOutput read_sweep_output(const std::string& dir);

/// The sweep that one run over all the shards' seeds would have written: runs in seed
/// order, counts over all of them, wall time and jobs summed, `header.shards` naming the
/// shard directories. Throws formation::ConfigError naming the shards when they differ in
/// scenario, inputs, faults, replay command or build, or when their seeds overlap or leave
/// a gap.
SweepOutput merge_sweep_outputs(const std::vector<SweepOutput>& shards);

}  // namespace harness
