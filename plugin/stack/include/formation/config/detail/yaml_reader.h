#pragma once

// Reading validated values out of YAML: the one set of helpers behind every loader of the
// project (formation configs, map files, the harness's scenarios), so every file reports
// errors the same way. A detail header: it includes yaml-cpp, so only loaders' sources
// include it, never other headers.

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "formation/common/angle.h"
#include "formation/config/config_error.h"

namespace formation::yaml_reader {

// A range check: returns the problem ("must be > 0") or an empty string.
using Check = std::function<std::string(double)>;

inline Check positive() {
  return [](double v) { return v > 0.0 ? "" : std::string("must be > 0"); };
}
/// Any finite number (finiteness is checked when the value is read).
inline Check any_value() {
  return [](double) { return std::string(); };
}
inline Check non_negative() {
  return [](double v) { return v >= 0.0 ? "" : std::string("must be >= 0"); };
}
inline Check greater_than(double low) {
  return [low](double v) {
    std::ostringstream problem;
    problem << "must be > " << low;
    return v > low ? std::string() : problem.str();
  };
}
inline Check between(double low, double high) {
  return [low, high](double v) {
    std::ostringstream problem;
    problem << "must be in [" << low << ", " << high << "]";
    return v >= low && v <= high ? std::string() : problem.str();
  };
}
inline Check strictly_between(double low, double high) {
  return [low, high](double v) {
    std::ostringstream problem;
    problem << "must be in (" << low << ", " << high << ")";
    return v > low && v < high ? std::string() : problem.str();
  };
}

inline std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a map";
}

// Where errors point: the source name and, when known, the line of the node.
class Context {
 public:
  explicit Context(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& problem) const {
    std::string where = source_;
    if (node.IsDefined() && node.Mark().line >= 0) {
      where += ":" + std::to_string(node.Mark().line + 1);
    }
    throw ConfigError(where, key, problem);
  }

 private:
  std::string source_;
};

inline std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

inline double read_real(const Context& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) ctx.fail(node, key, "expected a number, got " + describe(node));
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    ctx.fail(node, key, "expected a number, got " + describe(node));
  }
  if (!std::isfinite(value)) ctx.fail(node, key, "expected a finite number, got " + describe(node));
  return value;
}

inline std::string read_string(const Context& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    ctx.fail(node, key, "expected a non-empty string, got " + describe(node));
  }
  return node.Scalar();
}

/// The name of a map key: a plain scalar. YAML allows lists and maps as keys ("? [a, b]:"),
/// which no input of ours has; they are refused here, naming the map at `map_path`.
inline std::string key_name(const Context& ctx, const YAML::Node& key, const std::string& map_path) {
  if (!key.IsScalar()) ctx.fail(key, map_path.empty() ? "<top level>" : map_path, "expected plain key names, got " + describe(key) + " as a key");
  return key.Scalar();
}

// Reads the keys of one YAML map and, at finish(), rejects any key it was not asked for,
// so a misspelt option is an error instead of a silently ignored line.
class MapReader {
 public:
  MapReader(const Context& ctx, const YAML::Node& node, std::string path)
      : ctx_(ctx), node_(node), path_(std::move(path)) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
      ctx_.fail(node_, path_.empty() ? "<top level>" : path_, "expected a map, got " + describe(node_));
    }
  }

  bool has(const std::string& key) const { return present() && lookup(key).IsDefined(); }

  YAML::Node child(const std::string& key) {
    used_.insert(key);
    return present() ? lookup(key) : YAML::Node(YAML::NodeType::Undefined);
  }

  std::string key_path(const std::string& key) const { return join_path(path_, key); }

  double real(const std::string& key, double fallback, const Check& check) {
    const YAML::Node value = child(key);
    if (!value.IsDefined()) return fallback;
    const double number = read_real(ctx_, value, key_path(key));
    const std::string problem = check(number);
    if (!problem.empty()) ctx_.fail(value, key_path(key), problem + ", got " + value.Scalar());
    return number;
  }

  double angle_deg(const std::string& key, double fallback_rad, const Check& check_deg) {
    return deg_to_rad(real(key, rad_to_deg(fallback_rad), check_deg));
  }

  int integer(const std::string& key, int fallback, int low) {
    const YAML::Node value = child(key);
    if (!value.IsDefined()) return fallback;
    int number = 0;
    if (!value.IsScalar() || !YAML::convert<int>::decode(value, number)) {
      ctx_.fail(value, key_path(key), "expected a whole number, got " + describe(value));
    }
    if (number < low) {
      ctx_.fail(value, key_path(key),
                "must be >= " + std::to_string(low) + ", got " + value.Scalar());
    }
    return number;
  }

  bool boolean(const std::string& key, bool fallback) {
    const YAML::Node value = child(key);
    if (!value.IsDefined()) return fallback;
    bool result = false;
    if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) {
      ctx_.fail(value, key_path(key), "expected true or false, got " + describe(value));
    }
    return result;
  }

  template <typename Enum>
  Enum choice(const std::string& key, Enum fallback, const std::map<std::string, Enum>& names) {
    const YAML::Node value = child(key);
    if (!value.IsDefined()) return fallback;
    const std::string name = read_string(ctx_, value, key_path(key));
    const auto found = names.find(name);
    if (found == names.end()) {
      std::string allowed;
      for (const auto& entry : names) allowed += (allowed.empty() ? "" : ", ") + entry.first;
      ctx_.fail(value, key_path(key), "expected one of " + allowed + ", got '" + name + "'");
    }
    return found->second;
  }

  void finish() const {
    if (!present()) return;
    for (const auto& entry : node_) {
      const std::string key = key_name(ctx_, entry.first, path_);
      if (used_.count(key) == 0) ctx_.fail(entry.first, key_path(key), "unknown key");
    }
  }

 private:
  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  // Read through a const node: yaml-cpp's non-const operator[] may add the key. A key
  // that is not there comes back as yaml-cpp's "zombie" node, on which every query but
  // IsDefined() throws; it is replaced by a plain undefined node (found by fuzzing).
  YAML::Node lookup(const std::string& key) const {
    const YAML::Node& node = node_;
    const YAML::Node found = node[key];
    return found.IsDefined() ? found : YAML::Node(YAML::NodeType::Undefined);
  }

  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

inline Eigen::Vector2d read_point(const Context& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 2) {
    ctx.fail(node, key, "expected [x, y] in metres, got " + describe(node));
  }
  return {read_real(ctx, node[0], key + "[0]"), read_real(ctx, node[1], key + "[1]")};
}

/// Parses YAML text whose top level must be a map; `source` names it in errors (the YAML
/// error's line is given).
inline YAML::Node parse_yaml_map(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw ConfigError(source + ":" + std::to_string(error.mark.line + 1), "<yaml>", "not valid YAML: " + error.msg);
  }
  if (!root.IsMap()) Context(source).fail(root, "<top level>", "expected a map, got " + describe(root));
  return root;
}

/// The whole text of the file at `path`; throws ConfigError when it cannot be read.
inline std::string read_text_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path, "<file>", "cannot be read");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// Reads the file at `path` and parses it as parse_yaml_map() does.
inline YAML::Node load_yaml_map(const std::string& path) { return parse_yaml_map(read_text_file(path), path); }

}  // namespace formation::yaml_reader
