#include "harness/run/sweep_identity.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace harness {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

void mix(std::uint64_t* hash, const unsigned char* bytes, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    *hash ^= bytes[k];
    *hash *= kFnvPrime;
  }
}

}  // namespace

std::string files_fingerprint(const std::vector<std::string>& paths) {
  std::uint64_t hash = kFnvOffset;
  std::vector<char> buffer(1 << 16);
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot be read to fingerprint the sweep's inputs");
    in.seekg(0, std::ios::end);
    const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);
    mix(&hash, reinterpret_cast<const unsigned char*>(&size), sizeof size);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      mix(&hash, reinterpret_cast<const unsigned char*>(buffer.data()), static_cast<std::size_t>(in.gcount()));
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string running_executable_fingerprint() { return files_fingerprint({"/proc/self/exe"}); }

}  // namespace harness
