// The base level of a texture while it is being generated: a periodic square of float albedo
// texels, with per-texel field evaluation (parallel, deterministic) and anti-aliased painting of
// sharp shapes (analytic coverage), both wrapping across the tile edges.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace sim::texture_internal {

// A shape on the surface, in metres. Rectangles may be rotated; a rectangle whose half extent
// reaches half the tile along an axis is a band spanning the whole tile along that axis.
struct Shape {
  enum class Kind { kRect, kDisc, kRing };
  Kind kind = Kind::kRect;
  double cx = 0, cy = 0;  // centre [m]
  double hx = 0,
         hy = 0;     // rect: half extents [m]; disc: hx = radius; ring: hx radius, hy half width
  double angle = 0;  // rect rotation, counter-clockwise [rad]

  static Shape Rect(double cx, double cy, double hx, double hy, double angle = 0) {
    return {Kind::kRect, cx, cy, hx, hy, angle};
  }
  static Shape Disc(double cx, double cy, double r) { return {Kind::kDisc, cx, cy, r, 0, 0}; }
  static Shape Ring(double cx, double cy, double r, double half_width) {
    return {Kind::kRing, cx, cy, r, half_width, 0};
  }
};

class Canvas {
 public:
  // `size` texels per side over `period_m` metres (at scale 1).
  Canvas(int size, double period_m);

  int size() const { return size_; }
  double period_m() const { return period_m_; }
  double texel_m() const { return period_m_ / size_; }
  const std::vector<float>& texels() const { return texels_; }
  // Hands the texels over (the canvas is empty afterwards), sparing a 4 MB copy.
  std::vector<float> TakeTexels() { return std::move(texels_); }
  float At(int x, int y) const { return texels_[Index(x, y)]; }

  // texel = fn(x_m, y_m, texel) at every texel centre. Rows run in parallel; each texel depends
  // only on its own coordinates and value, so the result does not depend on the thread count.
  template <typename Fn>
  void Apply(Fn&& fn) {
    tbb::parallel_for(tbb::blocked_range<int>(0, size_), [&](const tbb::blocked_range<int>& r) {
      for (int y = r.begin(); y != r.end(); ++y) {
        const double y_m = (y + 0.5) * texel_m();
        float* row = &texels_[size_t(y) * size_];
        for (int x = 0; x < size_; ++x) row[x] = fn((x + 0.5) * texel_m(), y_m, row[x]);
      }
    });
  }

  // Blends `value` into the texels under the shape with weight opacity * coverage, where the
  // coverage is the (analytic, box-filtered) fraction of the texel inside the shape.
  void Paint(const Shape& shape, float value, float opacity = 1.0f);
  // Multiplies the texels under the shape by lerp(1, factor, coverage), e.g. for shadows.
  void Darken(const Shape& shape, float factor);

 private:
  size_t Index(int x, int y) const;
  // Calls fn(texel&, coverage) for every texel the shape touches (coverage > 0).
  template <typename Fn>
  void ForEachCovered(const Shape& shape, Fn&& fn);

  int size_;
  double period_m_;
  std::vector<float> texels_;
};

}  // namespace sim::texture_internal
