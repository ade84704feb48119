// Deterministic jitter for stratified sampling: two uniform numbers in
// [0, 1) from (seed, stratum group, stratum), by splitmix64. A hash rather
// than a random engine so that every stratum's sample is independent of the
// order (and thread) in which the strata are filled.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>

namespace climbcover::coverage {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::pair<double, double> jitter(std::uint64_t seed, std::size_t group, std::size_t k) {
  const std::uint64_t h = splitmix64(splitmix64(seed ^ (std::uint64_t(group) * 0xD6E8FEB86659FD93ull)) + k);
  const double scale = 1.0 / double(std::uint64_t(1) << 32);
  return {double(h >> 32) * scale, double(h & 0xFFFFFFFFull) * scale};
}

}  // namespace climbcover::coverage
