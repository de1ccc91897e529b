#include "sim/texture/noise.h"

#include <stdexcept>
#include <utility>

namespace sim::texture_internal {
namespace {

// Gradient noise of one octave: the hashed gradients at the cell corners dotted with the
// offsets, blended with the quintic fade (zero at lattice points).
float GradientOctave(const float* g, int x0, int x1, int y0, int y1, int cells_x, float dx,
                     float dy) {
  const float* r0 = g + 2 * size_t(y0) * cells_x;
  const float* r1 = g + 2 * size_t(y1) * cells_x;
  const float n00 = r0[2 * x0] * dx + r0[2 * x0 + 1] * dy;
  const float n10 = r0[2 * x1] * (dx - 1.0f) + r0[2 * x1 + 1] * dy;
  const float n01 = r1[2 * x0] * dx + r1[2 * x0 + 1] * (dy - 1.0f);
  const float n11 = r1[2 * x1] * (dx - 1.0f) + r1[2 * x1 + 1] * (dy - 1.0f);
  const float sx = Fade(dx), sy = Fade(dy);
  const float a = n00 + (n10 - n00) * sx, b = n01 + (n11 - n01) * sx;
  return 1.4f * (a + (b - a) * sy);
}

float ValueOctave(const float* v, int x0, int x1, int y0, int y1, int cells_x, float dx, float dy) {
  const float* r0 = v + size_t(y0) * cells_x;
  const float* r1 = v + size_t(y1) * cells_x;
  const float sx = Fade(dx), sy = Fade(dy);
  const float a = r0[x0] + (r0[x1] - r0[x0]) * sx, b = r1[x0] + (r1[x1] - r1[x0]) * sx;
  return a + (b - a) * sy;
}

}  // namespace

Fbm::Fbm(uint64_t key, int cells_x, int cells_y, int octaves, float gain, bool gradient)
    : gradient_(gradient) {
  if (cells_x < 1 || cells_y < 1 || octaves < 1) {
    throw std::invalid_argument("Fbm: cells and octaves must be >= 1");
  }
  float total = 0.0f, amplitude = 1.0f;
  for (int k = 0; k < octaves; ++k, amplitude *= gain) {
    const int cx = cells_x << k, cy = cells_y << k;
    const uint64_t octave_key = SubKey(key, uint64_t(k));
    Octave o{cx, cy, amplitude, std::vector<float>(size_t(cx) * cy * (gradient ? 2 : 1))};
    for (int y = 0; y < cy; ++y) {
      for (int x = 0; x < cx; ++x) {
        const uint64_t h = Hash2(octave_key, x, y);
        const size_t i = size_t(y) * cx + x;
        if (gradient) {
          o.lattice[2 * i] = ToUnit(h) * 2.0f - 1.0f;
          o.lattice[2 * i + 1] = float((h >> 8) & 0xffff) * (2.0f / 65535.0f) - 1.0f;
        } else {
          o.lattice[i] = ToUnit(h) * 2.0f - 1.0f;
        }
      }
    }
    octaves_.push_back(std::move(o));
    total += amplitude;
  }
  for (Octave& o : octaves_) o.amplitude /= total;
}

float Fbm::operator()(float u, float v) const {
  float sum = 0.0f;
  for (const Octave& o : octaves_) {
    const float x = u * float(o.cells_x), y = v * float(o.cells_y);
    const int64_t ix = FloorToInt(x), iy = FloorToInt(y);
    const float dx = x - float(ix), dy = y - float(iy);
    const int x0 = WrapIndex(ix, o.cells_x), y0 = WrapIndex(iy, o.cells_y);
    const int x1 = x0 + 1 == o.cells_x ? 0 : x0 + 1, y1 = y0 + 1 == o.cells_y ? 0 : y0 + 1;
    const float n = gradient_ ? GradientOctave(o.lattice.data(), x0, x1, y0, y1, o.cells_x, dx, dy)
                              : ValueOctave(o.lattice.data(), x0, x1, y0, y1, o.cells_x, dx, dy);
    sum += o.amplitude * n;
  }
  return sum;
}

}  // namespace sim::texture_internal
