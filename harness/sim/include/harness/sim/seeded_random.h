#pragma once

#include <cstdint>
#include <random>

namespace harness {

/// The random generator of one component of a run (a robot's laser, the radio, ...),
/// derived from the run's seed and the component's own number, so that every draw of a
/// run follows from its seed alone and components do not disturb each other's sequences.
inline std::mt19937_64 component_generator(std::uint64_t run_seed, std::uint64_t component) {
  std::seed_seq sequence{static_cast<std::uint32_t>(run_seed), static_cast<std::uint32_t>(run_seed >> 32),
                         static_cast<std::uint32_t>(component), static_cast<std::uint32_t>(component >> 32)};
  return std::mt19937_64(sequence);
}

/// Component numbers, so two components never share a generator.
enum class Component : std::uint64_t {
  kLaser = 1,
  kLocalisation = 2,
  kRadio = 3,
  kPeople = 4,
  kFaults = 5,
  kOdometry = 6,
  kTiming = 7,
};

inline std::uint64_t component_id(Component kind, std::uint64_t index) {
  return (static_cast<std::uint64_t>(kind) << 32) | index;
}

}  // namespace harness
