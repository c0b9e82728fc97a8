// The scenario loader fed arbitrary YAML. Bad input must end in formation::ConfigError and
// nothing else. The input is written into a folder of this process's own that links the
// demo map and the triangle config, so inputs can name `narrowing_corridor.yaml` and
// `triangle.yaml` and get past the files to the rest of the format.
#include <filesystem>

#include <unistd.h>

#include "formation/config/config_error.h"
#include "fuzz_input_file.h"
#include "harness/scenario/load_scenario.h"

namespace {

std::string scenario_folder() {
  namespace fs = std::filesystem;
  static const std::string folder = [] {
    const fs::path dir = fs::temp_directory_path() / ("formation_fuzz_scenarios_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path source(FORMATION_SOURCE_DIR);
    for (const fs::path& file : {source / "maps/demo/narrowing_corridor.yaml", source / "maps/demo/narrowing_corridor.pgm",
                                 source / "plugin/config/triangle.yaml"}) {
      std::error_code ignored;
      fs::create_symlink(file, dir / file.filename(), ignored);
    }
    return dir.string();
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = scenario_folder() + "/scenario.yaml";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    harness::load_scenario(path);
  } catch (const formation::ConfigError&) {
  }
  return 0;
}
