#pragma once

#include <string>

namespace formation::driver {

/// The options of one driver block of a Player .cfg file, as raw text: what the Player
/// adapter reads from its ConfigFile section, and tests fill in by hand. Values are
/// tuples; a scalar option is a tuple of one.
class CfgSource {
 public:
  virtual ~CfgSource() = default;
  /// The number of values option `name` has, 0 when the block does not set it.
  virtual int value_count(const std::string& name) const = 0;
  /// Value `index` of option `name`, as written (quotes removed), 0 <= index < value_count.
  virtual std::string value(const std::string& name, int index) const = 0;
  /// Where the block is, for messages ("team.cfg, driver 'formation'").
  virtual std::string where() const = 0;
  /// Option `name`'s single value as a file path, a relative one resolved against the
  /// .cfg file's folder.
  virtual std::string file_value(const std::string& name) const = 0;
};

}  // namespace formation::driver
