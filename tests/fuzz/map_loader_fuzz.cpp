// The map loader fed arbitrary map_server YAML (first byte even) or an arbitrary image
// beside a valid YAML (first byte odd). Bad input must end in formation::ConfigError and
// nothing else; a loaded map must be consistent.
#include <cstdlib>

#include "formation/config/config_error.h"
#include "formation/maps/load_map.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string yaml_path;
  if (data[0] % 2 == 0) {
    yaml_path = formation::fuzz::write_input(data + 1, size - 1, "map.yaml");
  } else {
    const std::string image = formation::fuzz::write_input(data + 1, size - 1, "map.pgm");
    const std::string yaml = "image: " + image + "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                             "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    yaml_path = formation::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(yaml.data()), yaml.size(), "map.yaml");
  }
  try {
    const formation::OccupancyMap map = formation::load_map_server_yaml(yaml_path);
    const auto& g = map.geometry;
    if (g.width <= 0 || g.height <= 0 || !(g.resolution_m > 0.0) ||
        map.cells.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height)) {
      std::abort();
    }
  } catch (const formation::ConfigError&) {
  }
  return 0;
}
