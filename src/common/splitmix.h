#pragma once
// splitmix64 (Steele, Lea, Flood 2014): a tiny, portable, seedable generator. Used instead of
// std distributions, whose output differs between standard libraries: the same seed must
// give the same draws, and so the same result files, on every machine.

#include <cstdint>

namespace mrms {

// Next 64-bit draw; advances the state *s.
inline std::uint64_t splitmix(std::uint64_t* s) {
  std::uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::uint64_t* s) { return static_cast<double>(splitmix(s) >> 11) * 0x1.0p-53; }

}  // namespace mrms
