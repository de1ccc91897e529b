#include "mmvo/frontend/stereo_matcher.h"

#include <algorithm>
#include <cstdlib>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#include <limits>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

// SAD between the patch of `a` at (xa, y) and of `b` at (xb, y); both patches inside.
int PatchSadScalar(const Image8& a, int xa, const Image8& b, int xb, int y, int r) {
  int sad = 0;
  for (int dy = -r; dy <= r; ++dy) {
    const uint8_t* pa = &a.at(xa - r, y + dy);
    const uint8_t* pb = &b.at(xb - r, y + dy);
    for (int dx = 0; dx <= 2 * r; ++dx) sad += std::abs(int(pa[dx]) - int(pb[dx]));
  }
  return sad;
}

#ifdef __SSE2__
// The same with one PSADBW per patch row (SSE2 is part of every x86-64 CPU): 16 bytes are
// loaded and the ones past the patch masked to zero on both sides. The loads reach up to
// 15 - 2r bytes past the patch, which the caller keeps inside the image buffer.
int PatchSad(const Image8& a, int xa, const Image8& b, int xb, int y, int r) {
  auto fits = [&](const Image8& image, int x) {  // the last row's 16-byte load stays inside
    return size_t(y + r) * image.width + (x - r) + 16 <= image.pixels.size();
  };
  if (2 * r + 1 > 16 || !fits(a, xa) || !fits(b, xb)) return PatchSadScalar(a, xa, b, xb, y, r);
  // 16 bytes read from &kMaskBytes[16 - w] are w times 0xFF, then zeros.
  static constexpr uint8_t kMaskBytes[32] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                             0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  const __m128i mask =
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(&kMaskBytes[16 - (2 * r + 1)]));
  __m128i sum = _mm_setzero_si128();
  for (int dy = -r; dy <= r; ++dy) {
    const __m128i pa = _mm_and_si128(
        mask, _mm_loadu_si128(reinterpret_cast<const __m128i*>(&a.at(xa - r, y + dy))));
    const __m128i pb = _mm_and_si128(
        mask, _mm_loadu_si128(reinterpret_cast<const __m128i*>(&b.at(xb - r, y + dy))));
    sum = _mm_add_epi64(sum, _mm_sad_epu8(pa, pb));
  }
  return _mm_cvtsi128_si32(sum) + _mm_cvtsi128_si32(_mm_srli_si128(sum, 8));
}
#else
int PatchSad(const Image8& a, int xa, const Image8& b, int xb, int y, int r) {
  return PatchSadScalar(a, xa, b, xb, y, r);
}
#endif

struct Search {
  int best = -1;        // disparity of the minimum
  double subpixel = 0;  // refined disparity
  bool unique = false;
};

// Costs of matching `from` at x against `to` at x + sign * d for d in [d0, d1].
Search SearchRow(const Image8& from, const Image8& to, int x, int y, int sign,
                 const StereoMatchOptions& o) {
  const int r = o.patch_radius;
  std::vector<int> cost(o.max_disparity_px + 2, std::numeric_limits<int>::max());
  Search s;
  int best_cost = std::numeric_limits<int>::max();
  for (int d = o.min_disparity_px; d <= o.max_disparity_px; ++d) {
    const int xt = x + sign * d;
    if (xt - r < 0 || xt + r >= to.width) break;
    cost[d] = PatchSad(from, x, to, xt, y, r);
    if (cost[d] < best_cost) best_cost = cost[d], s.best = d;
  }
  if (s.best < 0) return s;
  int second = std::numeric_limits<int>::max();
  for (int d = o.min_disparity_px; d <= o.max_disparity_px; ++d) {
    if (std::abs(d - s.best) > 1) second = std::min(second, cost[d]);
  }
  s.unique = best_cost < o.uniqueness * double(second);
  s.subpixel = s.best;
  if (s.best > o.min_disparity_px && cost[s.best + 1] != std::numeric_limits<int>::max()) {
    const double a = cost[s.best - 1], b = cost[s.best], c = cost[s.best + 1];
    // Equiangular (V) fit: SAD grows linearly away from its minimum, so a parabola would
    // pull sub-pixel disparities towards whole pixels ("pixel locking").
    const double rise = std::max(a, c) - b;
    if (rise > 0) s.subpixel = s.best + 0.5 * (a - c) / rise;
  }
  return s;
}

}  // namespace

std::string StereoMatchOptions::Check() const {
  if (patch_radius < 1) return "patch_radius must be >= 1";
  if (min_disparity_px < 1 || max_disparity_px <= min_disparity_px) {
    return "disparity range must satisfy 1 <= min < max";
  }
  if (!(uniqueness > 0 && uniqueness <= 1)) return "uniqueness must be in (0, 1]";
  if (!(max_lr_difference_px >= 0) || !(sigma_disparity_px > 0)) {
    return "max_lr_difference_px must be >= 0 and sigma_disparity_px > 0";
  }
  return "";
}

std::vector<StereoMatch> MatchStereo(const Image8& left, const Image8& right,
                                     const std::vector<Feature>& features, const StereoRig& rig,
                                     const StereoMatchOptions& o) {
  CheckOptions(o, "stereo options");
  std::vector<StereoMatch> matches;
  const int r = o.patch_radius;
  for (int i = 0; i < int(features.size()); ++i) {
    const int x = int(features[i].u), y = int(features[i].v);
    if (x - r < 0 || x + r >= left.width || y - r < 0 || y + r >= left.height) continue;
    const Search forward = SearchRow(left, right, x, y, -1, o);
    if (forward.best < 0 || !forward.unique) continue;
    // Left-right check: the right patch must find its way back to this left pixel.
    const Search back = SearchRow(right, left, x - forward.best, y, +1, o);
    if (back.best < 0 || std::abs(back.subpixel - forward.subpixel) > o.max_lr_difference_px) {
      continue;
    }
    const Vec2 pixel(features[i].u, features[i].v);
    matches.push_back(
        {i, forward.subpixel, Triangulate(rig, pixel, forward.subpixel, o.sigma_disparity_px)});
  }
  return matches;
}

}  // namespace mmvo
