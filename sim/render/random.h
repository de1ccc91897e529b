// Counter-based random numbers: a value depends only on (seed, purpose, indices), never on the
// order in which threads ask, so renders are identical for any thread count.
#pragma once

#include <cstdint>

namespace sim {

inline uint64_t Mix64(uint64_t x) {  // SplitMix64 finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline uint64_t HashKey(uint64_t a, uint64_t b, uint64_t c = 0, uint64_t d = 0) {
  return Mix64(Mix64(Mix64(Mix64(a) ^ b) ^ c) ^ d);
}

// kPixelJitter: sample positions in the pixel and sample times (one hash per sample).
enum class RandomPurpose : uint64_t { kPixelJitter = 1, kSensorNoise = 3, kLidarNoise = 4 };

}  // namespace sim
