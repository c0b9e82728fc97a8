// The formation-config parser fed arbitrary text. Bad input must end in
// formation::ConfigError and nothing else.
#include <string>

#include "formation/config/config_error.h"
#include "formation/config/load_formation_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    formation::parse_formation_config(text, "fuzz.yaml");
  } catch (const formation::ConfigError&) {
  }
  return 0;
}
