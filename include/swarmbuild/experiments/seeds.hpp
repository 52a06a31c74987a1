#pragma once
/// \file
/// Per-run seeds for sweeps: a run's seed is a hash of the base seed, the experiment's name,
/// the run's parameters (as a canonical text) and the run index, so it depends on what the
/// run is and never on when or on which thread it runs.

#include <cstdint>
#include <string_view>

#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::experiments {

/// FNV-1a (64-bit) of `text`: a stable hash of canonical parameter strings.
[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

/// The seed of run `run` of `experiment` with parameters `params` (a canonical text such as
/// "algorithm=inert;robots=5"), under the base seed `base`.
[[nodiscard]] constexpr std::uint64_t run_seed(std::uint64_t base, std::string_view experiment, std::string_view params,
                                               std::uint64_t run) {
  std::uint64_t s = world::mix_seed(base, fnv1a(experiment));
  s = world::mix_seed(s, fnv1a(params));
  return world::mix_seed(s, run);
}

}  // namespace swarmbuild::experiments
