#pragma once
// Shared by the benchmarks: the algorithm a benchmark's first argument names.

namespace swarmbuild::bench {

/// The algorithm argument of a benchmark: 0 inert, 1 communicative.
inline constexpr const char* kAlgorithms[] = {"inert", "communicative"};

}  // namespace swarmbuild::bench
