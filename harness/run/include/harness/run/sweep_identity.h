#pragma once

#include <string>
#include <vector>

namespace harness {

/// FNV-1a (64 bit) of the files' bytes, in the given order, each preceded by its size, as
/// 16 hex digits. Equal fingerprints mean the same inputs, whatever the files' paths.
/// Throws std::runtime_error naming a file that cannot be read.
std::string files_fingerprint(const std::vector<std::string>& paths);

/// files_fingerprint of the executable this process runs (/proc/self/exe): shards made by
/// different builds differ here even when their sources and scenario agree.
std::string running_executable_fingerprint();

}  // namespace harness
