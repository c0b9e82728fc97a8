#pragma once

#include <cstddef>
#include <functional>

namespace harness {

/// Runs `work(i)` for every i in [0, count) on `jobs` threads (>= 1, the caller's among
/// them), each index once, and calls `progress(done, count)` (may be empty), serialised,
/// after each. What `work(i)` computes must depend on i alone, so results do not depend
/// on the number of threads: the sweep's and the suite's determinism rests on it.
void run_in_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& work,
                     const std::function<void(std::size_t, std::size_t)>& progress);

}  // namespace harness
