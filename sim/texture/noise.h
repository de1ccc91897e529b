// Counter-based random numbers and periodic lattice noise for the texture generators.
//
// Every random number is a pure function of (key, counters): texels do not depend on evaluation
// order, thread count or the standard library's distributions, so a spec always gives the same
// tile. Noise lattices have an integer number of cells per tile and wrap, so tiles are seamless.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace sim::texture_internal {

// splitmix64's finaliser: a bijective 64-bit mix with full avalanche.
inline uint64_t Mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A new key for a sub-purpose (an octave, a layer, a tile cell), so streams never overlap.
inline uint64_t SubKey(uint64_t key, uint64_t purpose) {
  return Mix64(key ^ Mix64(purpose + 0x9e3779b97f4a7c15ULL));
}

// Hash of a lattice point; x, y are already wrapped to the lattice period.
inline uint64_t Hash2(uint64_t key, int64_t x, int64_t y) {
  return Mix64(key ^ (uint64_t(x) * 0x9e3779b97f4a7c15ULL) ^
               (uint64_t(y) * 0xc2b2ae3d27d4eb4fULL + 0x165667b19e3779f9ULL));
}

// Top 24 bits as a float in [0, 1): exact in float, identical on every platform.
inline float ToUnit(uint64_t h) { return float(h >> 40) * (1.0f / 16777216.0f); }

// FNV-1a of a name, so that the same seed gives unrelated tiles for different kinds.
inline uint64_t HashName(std::string_view name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : name) h = (h ^ uint8_t(c)) * 0x100000001b3ULL;
  return h;
}

// Sequential counter-based generator for shape layouts: the n-th draw is Mix64(key + n * phi),
// i.e. splitmix64, whose output is fixed by definition (unlike std:: distributions).
class Rng {
 public:
  explicit Rng(uint64_t key) : key_(Mix64(key)) {}
  float Uniform() { return ToUnit(Mix64(key_ + (++counter_) * 0x9e3779b97f4a7c15ULL)); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  int Int(int n) { return std::min(n - 1, int(Uniform() * float(n))); }  // in [0, n)
  bool Chance(double p) { return Uniform() < p; }

 private:
  uint64_t key_;
  uint64_t counter_ = 0;
};

inline int WrapIndex(int64_t i, int n) {
  if (uint64_t(i) < uint64_t(n)) return int(i);  // the common case, without a division
  const int64_t r = i % n;
  return int(r < 0 ? r + n : r);
}

// floor() via truncation: baseline x86-64 has no SSE4.1 rounding, and std::floor would be a
// library call in the innermost loop of generation.
inline int64_t FloorToInt(float x) {
  const int64_t i = int64_t(x);
  return i - int64_t(x < float(i));
}

inline float Fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

// Periodic value noise in [-1, 1]: x, y in lattice cells, px, py cells per period.
inline float ValueNoise(uint64_t key, float x, float y, int px, int py) {
  const int64_t ix = FloorToInt(x), iy = FloorToInt(y);
  const float fx = float(ix), fy = float(iy);
  const int x0 = WrapIndex(ix, px), y0 = WrapIndex(iy, py);
  const int x1 = x0 + 1 == px ? 0 : x0 + 1, y1 = y0 + 1 == py ? 0 : y0 + 1;
  const float sx = Fade(x - fx), sy = Fade(y - fy);
  const float v00 = ToUnit(Hash2(key, x0, y0)), v10 = ToUnit(Hash2(key, x1, y0));
  const float v01 = ToUnit(Hash2(key, x0, y1)), v11 = ToUnit(Hash2(key, x1, y1));
  const float a = v00 + (v10 - v00) * sx, b = v01 + (v11 - v01) * sx;
  return 2.0f * (a + (b - a) * sy) - 1.0f;
}

// Fractal sum of `octaves` periodic noises, each twice the frequency and `gain` times the
// amplitude of the previous, normalised so the amplitudes sum to 1 (range about [-1, 1]).
// (u, v) are in tile units (1 = one tile); `cells_x`, `cells_y` are the coarsest lattice's cells
// per tile. Gradient (Perlin) noise is smooth without lattice blockiness; value noise is
// cheaper and suits fibres and grain. The lattices are hashed once into tables at
// construction, so evaluation (a million texels, several octaves) does no hashing.
class Fbm {
 public:
  Fbm(uint64_t key, int cells_x, int cells_y, int octaves, float gain, bool gradient = true);
  float operator()(float u, float v) const;

 private:
  struct Octave {
    int cells_x, cells_y;
    float amplitude;
    std::vector<float> lattice;  // value noise: one value per point; gradient: (gx, gy) pairs
  };
  std::vector<Octave> octaves_;
  bool gradient_;
};

}  // namespace sim::texture_internal
