#include "sim/texture/canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/texture/noise.h"

namespace sim::texture_internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Length of [lo, hi] inside the texel [x, x + 1] (texel units): the exact box-filter coverage
// of an axis-aligned edge pair.
double Overlap(double x, double lo, double hi) {
  return std::clamp(std::min(x + 1.0, hi) - std::max(x, lo), 0.0, 1.0);
}

// Coverage from a signed distance [texels]: a linear ramp one texel wide, exact for a straight
// edge crossing an axis-aligned texel and close otherwise. `cap` bounds thin or tiny shapes by
// their area so that sub-texel features keep their true average instead of a full texel.
double RampCoverage(double signed_distance, double cap) {
  return std::min(cap, std::clamp(0.5 - signed_distance, 0.0, 1.0));
}

double RotatedRectDistance(double dx, double dy, double c, double s, double hx, double hy) {
  const double lx = std::abs(c * dx + s * dy) - hx;
  const double ly = std::abs(-s * dx + c * dy) - hy;
  const double ox = std::max(lx, 0.0), oy = std::max(ly, 0.0);
  return std::sqrt(ox * ox + oy * oy) + std::min(std::max(lx, ly), 0.0);
}

// A shape converted to texel units, with its bounding box and its coverage function.
struct TexelShape {
  Shape s;  // centre and extents in texels
  bool band_x = false, band_y = false;
  double cos_a = 1, sin_a = 0;
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // unwrapped texel range, inclusive

  double Coverage(int x, int y) const {
    const double dx = x + 0.5 - s.cx, dy = y + 0.5 - s.cy;
    switch (s.kind) {
      case Shape::Kind::kRect:
        if (s.angle == 0.0) {
          const double ox = band_x ? 1.0 : Overlap(x, s.cx - s.hx, s.cx + s.hx);
          const double oy = band_y ? 1.0 : Overlap(y, s.cy - s.hy, s.cy + s.hy);
          return ox * oy;
        }
        return RampCoverage(RotatedRectDistance(dx, dy, cos_a, sin_a, s.hx, s.hy),
                            std::min(1.0, 2 * s.hx) * std::min(1.0, 2 * s.hy));
      case Shape::Kind::kDisc:
        return RampCoverage(std::hypot(dx, dy) - s.hx, std::min(1.0, kPi * s.hx * s.hx));
      case Shape::Kind::kRing:
        return RampCoverage(std::abs(std::hypot(dx, dy) - s.hx) - s.hy, std::min(1.0, 2 * s.hy));
    }
    return 0.0;
  }
};

TexelShape ToTexels(const Shape& shape, double texel_m, int size) {
  TexelShape t;
  t.s = shape;
  t.s.cx /= texel_m;
  t.s.cy /= texel_m;
  t.s.hx /= texel_m;
  t.s.hy /= texel_m;
  double ex = t.s.hx, ey = t.s.hy;  // half extents of the bounding box
  if (shape.kind == Shape::Kind::kRect) {
    t.cos_a = std::cos(shape.angle);
    t.sin_a = std::sin(shape.angle);
    if (shape.angle != 0.0) {
      ex = std::abs(t.cos_a) * t.s.hx + std::abs(t.sin_a) * t.s.hy;
      ey = std::abs(t.sin_a) * t.s.hx + std::abs(t.cos_a) * t.s.hy;
    } else {
      t.band_x = 2 * t.s.hx >= size;
      t.band_y = 2 * t.s.hy >= size;
    }
  } else if (shape.kind == Shape::Kind::kRing) {
    ex = ey = t.s.hx + t.s.hy;
  }
  auto range = [size](double c, double e, bool band, int* lo, int* hi) {
    *lo = band ? 0 : int(std::floor(c - e - 1.0));
    *hi = band ? size - 1 : std::min(int(std::ceil(c + e + 1.0)), *lo + size - 1);
  };
  range(t.s.cx, ex, t.band_x, &t.x0, &t.x1);
  range(t.s.cy, ey, t.band_y, &t.y0, &t.y1);
  return t;
}

}  // namespace

Canvas::Canvas(int size, double period_m)
    : size_(size), period_m_(period_m), texels_(size_t(size) * size, 0.0f) {
  if (size < 1 || (size & (size - 1)) != 0) {
    throw std::invalid_argument("texture canvas size must be a power of two");
  }
}

size_t Canvas::Index(int x, int y) const {
  return size_t(WrapIndex(y, size_)) * size_ + WrapIndex(x, size_);
}

template <typename Fn>
void Canvas::ForEachCovered(const Shape& shape, Fn&& fn) {
  const TexelShape t = ToTexels(shape, texel_m(), size_);
  for (int y = t.y0; y <= t.y1; ++y) {
    for (int x = t.x0; x <= t.x1; ++x) {
      const double coverage = t.Coverage(x, y);
      if (coverage > 0.0) fn(texels_[Index(x, y)], float(coverage));
    }
  }
}

void Canvas::Paint(const Shape& shape, float value, float opacity) {
  ForEachCovered(
      shape, [&](float& texel, float coverage) { texel += (value - texel) * opacity * coverage; });
}

void Canvas::Darken(const Shape& shape, float factor) {
  ForEachCovered(shape,
                 [&](float& texel, float coverage) { texel *= 1.0f + (factor - 1.0f) * coverage; });
}

}  // namespace sim::texture_internal
