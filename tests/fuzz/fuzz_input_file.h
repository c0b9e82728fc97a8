#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace formation::fuzz {

/// Writes a fuzzer input to a file of this process's own, for loaders that read files, and
/// returns its path. `name` tells the files of one target apart.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("formation_fuzz_" + std::to_string(::getpid()) + "_" + name)).string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace formation::fuzz
