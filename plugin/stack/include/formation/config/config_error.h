#pragma once

#include <stdexcept>
#include <string>

namespace formation {

/// A configuration that cannot be used. what() names the source (file and line where
/// known), the key path and the offending value, e.g.
/// "team.yaml:12: gains.spring_stiffness_N_per_m: must be >= 0, got -3".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& source, const std::string& key, const std::string& problem)
      : std::runtime_error(source + ": " + key + ": " + problem), key_(key) {}

  /// The dotted key path that is wrong ("formation.links[2].robots").
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace formation
