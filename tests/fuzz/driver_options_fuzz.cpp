// The Player driver's cfg-option translation fed arbitrary option blocks: each input line
// is "name value value ...". `config` is always the bundled triangle, unless the input
// names another. Bad blocks must end in formation::ConfigError and nothing else.
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "formation/config/config_error.h"
#include "formation/driver/driver_options.h"

namespace {

class FuzzCfg : public formation::driver::CfgSource {
 public:
  explicit FuzzCfg(std::map<std::string, std::vector<std::string>> options) : options_(std::move(options)) {}
  int value_count(const std::string& name) const override {
    const auto it = options_.find(name);
    return it == options_.end() ? 0 : static_cast<int>(it->second.size());
  }
  std::string value(const std::string& name, int index) const override { return options_.at(name).at(index); }
  std::string where() const override { return "fuzz.cfg"; }
  std::string file_value(const std::string& name) const override {
    const std::string& v = options_.at(name).at(0);
    return !v.empty() && v.front() == '/' ? v : std::string(FORMATION_SOURCE_DIR) + "/maps/demo/" + v;
  }

 private:
  std::map<std::string, std::vector<std::string>> options_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::map<std::string, std::vector<std::string>> options{{"config", {"../../plugin/config/triangle.yaml"}}};
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) continue;
    std::vector<std::string> values;
    for (std::string w; words >> w;) values.push_back(w);
    options[name] = values;
  }
  try {
    formation::driver::parse_driver_options(FuzzCfg(options));
  } catch (const formation::ConfigError&) {
  }
  return 0;
}
