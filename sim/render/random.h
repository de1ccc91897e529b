// Counter-based random numbers: a value depends only on (seed, purpose, indices), never on the
// order in which threads ask, so renders are identical for any thread count.
#pragma once

#include <cmath>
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

// Uniform in [0, 1) from the top 24 bits (exact in float).
inline float UnitFloat(uint64_t h) { return float(h >> 40) * (1.0f / 16777216.0f); }

// Two independent standard normals from one hash (Box-Muller on its two 32-bit halves).
inline void Gaussian2(uint64_t h, float& g0, float& g1) {
  const float u1 = (float(h >> 40) + 0.5f) * (1.0f / 16777216.0f);
  const float u2 = float((h >> 8) & 0xFFFFFF) * (1.0f / 16777216.0f);
  const float r = std::sqrt(-2.0f * std::log(u1));
  g0 = r * std::cos(6.28318531f * u2);
  g1 = r * std::sin(6.28318531f * u2);
}

// Purposes keep the streams of different uses apart.
// kPixelJitter: sample positions in the pixel and sample times (one hash per sample).
enum class RandomPurpose : uint64_t { kPixelJitter = 1, kSensorNoise = 3 };

}  // namespace sim
