#pragma once

#include <string>
#include <vector>

namespace harness {

/// One measured number behind an observation, with its unit ("m", "s", "cycles", "%", ...).
struct Figure {
  std::string name;
  double value = 0.0;
  std::string unit;
};

/// One of the paper's observations checked on a run: what is claimed, whether the run
/// shows it, and the figures that decide it.
struct Observation {
  std::string id;     ///< stable short name, e.g. "recovers_shape"
  std::string claim;  ///< the observation in words, with its threshold
  bool holds = false;
  std::vector<Figure> figures;
};

}  // namespace harness
