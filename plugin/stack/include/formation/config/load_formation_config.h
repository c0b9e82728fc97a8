#pragma once

#include <string>

#include "formation/config/config_error.h"
#include "formation/config/formation_config.h"

namespace formation {

/// Reads a formation config from the YAML file at `path` (format: plugin/config/README.md).
/// Every key is checked for type and range, unknown keys are rejected, and every key not
/// given takes the default of its option struct. Throws ConfigError naming the file, the
/// line, the key and the value on any problem, including an unreadable file.
FormationConfig load_formation_config(const std::string& path);

/// The same from YAML text; `source_name` names it in errors (a file name, "<cfg>").
FormationConfig parse_formation_config(const std::string& yaml_text, const std::string& source_name);

}  // namespace formation
