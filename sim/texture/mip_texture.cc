#include "sim/texture/mip_texture.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sim::texture_internal {
namespace {

constexpr float kToUnit = 1.0f / 65535.0f;

// Piecewise-linear log2 from the float's exponent and mantissa: exact at powers of two,
// monotonic and continuous, within 0.09 of log2, and far cheaper than std::log2. Returns a
// large negative number for zero, negatives and denormals.
inline float FastLog2(float x) {
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  const float mantissa = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u);
  return float(int32_t(bits >> 23) - 127) + (mantissa - 1.0f);
}

// floor() as an integer via truncation (baseline x86-64 has no SSE4.1 round instruction).
inline int64_t FloorToInt(float x) {
  const int64_t i = int64_t(x);
  return i - int64_t(x < float(i));
}

// One 2x2 box-filter reduction of a square level.
std::vector<float> Reduce(const std::vector<float>& fine, int fine_size) {
  const int n = fine_size / 2;
  std::vector<float> coarse(size_t(n) * n);
  for (int y = 0; y < n; ++y) {
    const float* r0 = &fine[size_t(2 * y) * fine_size];
    const float* r1 = r0 + fine_size;
    for (int x = 0; x < n; ++x) {
      coarse[size_t(y) * n + x] = 0.25f * (r0[2 * x] + r0[2 * x + 1] + r1[2 * x] + r1[2 * x + 1]);
    }
  }
  return coarse;
}

uint16_t Quantise(float albedo) {
  return uint16_t(std::clamp(albedo, 0.0f, 1.0f) * 65535.0f + 0.5f);
}

}  // namespace

MipTexture::MipTexture(std::vector<float> base, int size, double period_m) : period_m_(period_m) {
  if (size < 1 || size > (1 << 15) || (size & (size - 1)) != 0 ||
      base.size() != size_t(size) * size || !(period_m > 0)) {
    throw std::invalid_argument("MipTexture: size must be a power of two with size^2 texels");
  }
  double sum = 0;
  for (float a : base) sum += a;
  mean_ = float(sum / double(base.size()));
  base_per_m_ = float(size / period_m);

  texels_.reserve(size_t(size) * size * 4 / 3 + 16);
  std::vector<float> level = std::move(base);
  int n = size;
  while (true) {
    Level& info = levels_[num_levels_++];
    info.offset = uint32_t(texels_.size());
    info.size = n;
    info.mask = n - 1;
    info.per_m = float(n / period_m);
    for (float a : level) texels_.push_back(Quantise(a));
    if (n == 1) break;
    level = Reduce(level, n);
    n /= 2;
  }
  max_lod_ = float(num_levels_ - 1);
  top_ = float(texels_.back()) * kToUnit;
}

float MipTexture::Texel(int level, int x, int y) const {
  const Level& l = levels_[level];
  return float(texels_[l.offset + size_t(y & l.mask) * l.size + (x & l.mask)]) * kToUnit;
}

inline float MipTexture::Bilinear(const Level& level, float u_m, float v_m) const {
  // Texel i covers [i, i + 1) / per_m, so its centre is at (i + 0.5) / per_m.
  const float x = u_m * level.per_m - 0.5f, y = v_m * level.per_m - 0.5f;
  const int64_t xi = FloorToInt(x), yi = FloorToInt(y);
  const float fx = x - float(xi), fy = y - float(yi);
  const int32_t x0 = int32_t(xi) & level.mask, x1 = int32_t(xi + 1) & level.mask;
  const int32_t y0 = int32_t(yi) & level.mask, y1 = int32_t(yi + 1) & level.mask;
  const uint16_t* r0 = texels_.data() + level.offset + size_t(y0) * level.size;
  const uint16_t* r1 = texels_.data() + level.offset + size_t(y1) * level.size;
  const float a = float(r0[x0]) + (float(r0[x1]) - float(r0[x0])) * fx;
  const float b = float(r1[x0]) + (float(r1[x1]) - float(r1[x0])) * fx;
  return (a + (b - a) * fy) * kToUnit;
}

float MipTexture::Sample(float u_m, float v_m, float footprint_m) const {
  const float lod = FastLog2(footprint_m * base_per_m_);
  if (!(lod > 0.0f)) return Bilinear(levels_[0], u_m, v_m);  // also catches NaN footprints
  if (lod >= max_lod_) return top_;
  const int l = int(lod);
  // "Brilinear" filtering: blend the two levels only over the middle half of each octave of
  // footprint and use one level elsewhere. Still continuous in the footprint and band-limited,
  // at about half the lookups of full trilinear: texture lookups are the renderer's largest cost.
  const float t = std::clamp((lod - float(l)) * 2.0f - 0.5f, 0.0f, 1.0f);
  if (t == 0.0f) return Bilinear(levels_[l], u_m, v_m);
  if (t == 1.0f) return Bilinear(levels_[l + 1], u_m, v_m);
  const float fine = Bilinear(levels_[l], u_m, v_m);
  const float coarse = Bilinear(levels_[l + 1], u_m, v_m);
  return fine + (coarse - fine) * t;
}

}  // namespace sim::texture_internal
