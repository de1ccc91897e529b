#include "sim/texture/mip_texture.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sim::texture_internal {

// Per lane, the level a bilinear lookup reads.
struct LaneLevels {
  alignas(64) float per_m[MipTexture::kLanes];
  alignas(64) int32_t mask[MipTexture::kLanes];
  alignas(64) int32_t size[MipTexture::kLanes];
  const uint16_t* texels[MipTexture::kLanes];  // the level's first texel
};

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

constexpr int kLanes = MipTexture::kLanes;

// kLanes bilinear lookups, each at its own level, with MipTexture::Bilinear's arithmetic: the
// addresses and weights over all lanes, the 16-bit loads lane by lane, then the weights. int32
// floors equal Bilinear's int64 ones for |x| < 2^31 texels. Lanes whose `needed` is 0 load nothing
// (and get 0).
[[gnu::target_clones("avx2", "default")]] void BilinearLanes(const LaneLevels& level,
                                                             const float* u_m, const float* v_m,
                                                             const int32_t* needed, float* out) {
  alignas(64) int32_t i00[kLanes], i01[kLanes], i10[kLanes], i11[kLanes];
  alignas(64) float fx[kLanes], fy[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const float x = u_m[i] * level.per_m[i] - 0.5f, y = v_m[i] * level.per_m[i] - 0.5f;
    int32_t xi = int32_t(x), yi = int32_t(y);
    xi -= int32_t(x < float(xi));
    yi -= int32_t(y < float(yi));
    fx[i] = x - float(xi);
    fy[i] = y - float(yi);
    const int32_t mask = level.mask[i];
    const int32_t x0 = xi & mask, x1 = (xi + 1) & mask;
    const int32_t row0 = (yi & mask) * level.size[i], row1 = ((yi + 1) & mask) * level.size[i];
    i00[i] = row0 + x0, i01[i] = row0 + x1, i10[i] = row1 + x0, i11[i] = row1 + x1;
  }
  // Loaded as integers and converted over the lanes (exact either way). AVX2 gathers of the
  // texels were slower than these loads on the project's machine (AMD EPYC).
  alignas(64) int32_t t00[kLanes], t01[kLanes], t10[kLanes], t11[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    if (!needed[i]) {
      t00[i] = t01[i] = t10[i] = t11[i] = 0;
      continue;
    }
    const uint16_t* texels = level.texels[i];
    t00[i] = texels[i00[i]], t01[i] = texels[i01[i]];
    t10[i] = texels[i10[i]], t11[i] = texels[i11[i]];
  }
  for (int i = 0; i < kLanes; ++i) {
    const float f00 = float(t00[i]), f01 = float(t01[i]), f10 = float(t10[i]), f11 = float(t11[i]);
    const float a = f00 + (f01 - f00) * fx[i];
    const float b = f10 + (f11 - f10) * fx[i];
    out[i] = (a + (b - a) * fy[i]) * kToUnit;
  }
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

void MipTexture::LaneLevel(int level, LaneLevels& lanes, int i) const {
  const Level& l = levels_[level];
  lanes.per_m[i] = l.per_m, lanes.mask[i] = l.mask, lanes.size[i] = l.size;
  lanes.texels[i] = texels_.data() + l.offset;
}

void MipTexture::BroadcastLevel(int level, LaneLevels& lanes) const {
  const Level& l = levels_[level];
  std::fill(lanes.per_m, lanes.per_m + kLanes, l.per_m);
  std::fill(lanes.mask, lanes.mask + kLanes, l.mask);
  std::fill(lanes.size, lanes.size + kLanes, l.size);
  std::fill(lanes.texels, lanes.texels + kLanes, texels_.data() + l.offset);
}

// Sample's level choice as selects over the lanes: each lane reads level `first`; lanes in the
// middle of an octave also read `second` (first + 1) and blend by blend_t; lanes at the 1x1
// level take the constant top.
struct LaneChoice {
  alignas(64) float blend_t[kLanes];
  alignas(64) int32_t first[kLanes], second[kLanes], top[kLanes], blend[kLanes];
  int32_t blends = 0;       // non-zero when a lane blends
  int32_t other_level = 0;  // non-zero when the lanes read more than one level pair
};

inline float LaneValue(float x, int) { return x; }
inline float LaneValue(const float* x, int i) { return x[i]; }

// MaxLod: float (one texture) or const float* (a texture per lane).
template <typename MaxLod>
[[gnu::always_inline]] inline void ChooseLevels(const float* lod, MaxLod max_lod, LaneChoice& c) {
  // Two loops: the vectoriser does not take them as one.
  alignas(64) float fraction[kLanes];
  alignas(64) int32_t level[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const bool base = !(lod[i] > 0.0f);  // also NaN footprints
    const bool at_top = !base & (lod[i] >= LaneValue(max_lod, i));
    c.top[i] = at_top;
    const float in_range = (base | at_top) ? 0.0f : lod[i];
    level[i] = int32_t(in_range);
    fraction[i] = in_range - float(level[i]);
  }
  for (int i = 0; i < kLanes; ++i) {
    // std::clamp's selects, in the form the vectoriser takes.
    const float t = std::min(std::max(fraction[i] * 2.0f - 0.5f, 0.0f), 1.0f);
    c.blend[i] = (t > 0.0f) & (t < 1.0f);
    c.blend_t[i] = t;
    c.first[i] = level[i] + int32_t(t == 1.0f);
    c.second[i] = level[i] + int32_t(t > 0.0f);
    c.blends |= c.blend[i];
  }
  for (int i = 0; i < kLanes; ++i) {
    c.other_level |= (c.first[i] ^ c.first[0]) | (c.second[i] ^ c.second[0]);
  }
}

// The lookups at the chosen levels and the blend. Top: as MaxLod.
template <typename Top>
[[gnu::always_inline]] inline void FilterLanes(const LaneChoice& c, const LaneLevels& fine,
                                               const LaneLevels& coarse, const float* u_m,
                                               const float* v_m, Top top, float* albedo) {
  static constexpr int32_t kAll[kLanes] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  alignas(64) float a[kLanes], b[kLanes];
  BilinearLanes(fine, u_m, v_m, kAll, a);
  if (c.blends) {
    BilinearLanes(coarse, u_m, v_m, c.blend, b);
  } else {
    std::copy(a, a + kLanes, b);
  }
  for (int i = 0; i < kLanes; ++i) {
    const float blended = a[i] + (b[i] - a[i]) * c.blend_t[i];
    albedo[i] = c.top[i] ? LaneValue(top, i) : c.blend[i] ? blended : a[i];
  }
}

[[gnu::target_clones("avx2", "default")]] void MipTexture::SampleLanes(
    const MipTexture* const* textures, const float* u_m, const float* v_m, const float* footprint_m,
    float* albedo) {
  alignas(64) float lod[kLanes], max_lod[kLanes], top[kLanes];
  bool one_texture = true;
  for (int i = 0; i < kLanes; ++i) {
    lod[i] = footprint_m[i] * textures[i]->base_per_m_;
    max_lod[i] = textures[i]->max_lod_, top[i] = textures[i]->top_;
    one_texture &= textures[i] == textures[0];
  }
  for (int i = 0; i < kLanes; ++i) lod[i] = FastLog2(lod[i]);
  LaneChoice choice;
  ChooseLevels(lod, max_lod, choice);
  // A block mostly reads one texture at one or two levels.
  const bool one_level = one_texture && choice.other_level == 0;
  LaneLevels fine, coarse;
  if (one_level) {
    textures[0]->BroadcastLevel(choice.first[0], fine);
    textures[0]->BroadcastLevel(choice.second[0], coarse);
  } else {
    for (int i = 0; i < kLanes; ++i) {
      textures[i]->LaneLevel(choice.first[i], fine, i);
      textures[i]->LaneLevel(choice.second[i], coarse, i);
    }
  }
  FilterLanes(choice, fine, coarse, u_m, v_m, top, albedo);
}

// SampleLanes for lanes of this texture: its constants are scalars.
[[gnu::target_clones("avx2", "default")]] void MipTexture::SampleOneTexture(
    const float* u_m, const float* v_m, const float* footprint_m, float* albedo) const {
  alignas(64) float lod[kLanes];
  for (int i = 0; i < kLanes; ++i) lod[i] = FastLog2(footprint_m[i] * base_per_m_);
  LaneChoice choice;
  ChooseLevels(lod, max_lod_, choice);
  LaneLevels fine, coarse;
  if (choice.other_level == 0) {
    BroadcastLevel(choice.first[0], fine);
    BroadcastLevel(choice.second[0], coarse);
  } else {
    for (int i = 0; i < kLanes; ++i) {
      LaneLevel(choice.first[i], fine, i), LaneLevel(choice.second[i], coarse, i);
    }
  }
  FilterLanes(choice, fine, coarse, u_m, v_m, top_, albedo);
}

void MipTexture::SampleBatch(int n, const float* u_m, const float* v_m, const float* footprint_m,
                             float* albedo) const {
  alignas(64) float u[kLanes], v[kLanes], footprint[kLanes], out[kLanes];
  for (int start = 0; start < n; start += kLanes) {
    const int lanes = std::min(kLanes, n - start);
    if (lanes == kLanes) {
      SampleOneTexture(u_m + start, v_m + start, footprint_m + start, albedo + start);
      continue;
    }
    // A partial block: the spare lanes repeat the first point.
    for (int i = 0; i < kLanes; ++i) {
      const int k = start + (i < lanes ? i : 0);
      u[i] = u_m[k], v[i] = v_m[k], footprint[i] = footprint_m[k];
    }
    SampleOneTexture(u, v, footprint, out);
    std::copy(out, out + lanes, albedo + start);
  }
}

}  // namespace sim::texture_internal
