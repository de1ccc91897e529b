// Test images: smooth random texture (random grey levels on a coarse lattice, interpolated), and
// its copy shifted right-to-left by a known disparity, as a rectified right image would see a
// fronto-parallel plane.
#pragma once

#include <cmath>
#include <cstdint>

#include "mmvo/io/image.h"

namespace mmvo::testing {

inline double LatticeTexture(double x, double y, uint32_t seed, double contrast) {
  auto value = [&](int i, int j) {
    uint32_t h = uint32_t(i) * 73856093u ^ uint32_t(j) * 19349663u ^ seed * 83492791u;
    h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
    return double(h & 0xFF);
  };
  const double gx = x / 4.0, gy = y / 4.0;
  const int i = int(std::floor(gx)), j = int(std::floor(gy));
  const double fx = gx - i, fy = gy - j;
  const double a = value(i, j) + (value(i + 1, j) - value(i, j)) * fx;
  const double b = value(i, j + 1) + (value(i + 1, j + 1) - value(i, j + 1)) * fx;
  return 128 + contrast * (a + (b - a) * fy - 128);
}

// right(x, y) = left(x + disparity, y).
inline void StereoPair(int width, int height, double disparity, double contrast, Image8& left,
                       Image8& right) {
  left = Image8(width, height);
  right = Image8(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      left.at(x, y) = uint8_t(std::lround(LatticeTexture(x, y, 7, contrast)));
      right.at(x, y) = uint8_t(std::lround(LatticeTexture(x + disparity, y, 7, contrast)));
    }
  }
}

}  // namespace mmvo::testing
