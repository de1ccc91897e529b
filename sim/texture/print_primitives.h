// Printed-matter primitives shared by the poster, noticeboard and crate generators: text as
// word dashes or glyph strokes, barcodes and arrows, drawn in a (possibly rotated) local frame.
#pragma once

#include <cmath>

#include "sim/texture/canvas.h"
#include "sim/texture/noise.h"

namespace sim::texture_internal {

// A local frame on the surface: x to the right, y along +v, origin (ox, oy), rotated by
// `angle`. Axis-aligned frames keep angle exactly 0 so shapes take the exact coverage path.
struct Frame {
  double ox = 0, oy = 0, angle = 0;

  Shape Rect(double x, double y, double hx, double hy, double extra_angle = 0) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return Shape::Rect(ox + c * x - s * y, oy + s * x + c * y, hx, hy, angle + extra_angle);
  }
  Shape Disc(double x, double y, double r) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return Shape::Disc(ox + c * x - s * y, oy + s * x + c * y, r);
  }
  Shape Ring(double x, double y, double r, double half_width) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return Shape::Ring(ox + c * x - s * y, oy + s * x + c * y, r, half_width);
  }
};

// Ink of small print: the dashes stand for whole words, so their opacity is the glyphs'
// average ink coverage rather than 1.
struct Ink {
  float albedo = 0.1f;
  float opacity = 1.0f;
};

// One line of words of x-height `h`, from x0 over at most `width`, centred on y [m, local].
void TextLine(Canvas& c, Rng& rng, const Frame& f, double x0, double y, double width, double h,
              Ink ink);
// Lines of x-height `h` filling the box (x0, y0, width, height), ragged paragraph ends.
void TextBlock(Canvas& c, Rng& rng, const Frame& f, double x0, double y0, double width,
               double height, double h, Ink ink);
// Large lettering made of glyph strokes (stems, bars, bowls, diagonals) of cap height `h`,
// one line from x0 over at most `width`, centred on y.
void Headline(Canvas& c, Rng& rng, const Frame& f, double x0, double y, double width, double h,
              Ink ink);
// A barcode: bars of random widths over the box (x0, y0, width, height).
void Barcode(Canvas& c, Rng& rng, const Frame& f, double x0, double y0, double width, double height,
             Ink ink);
// An arrow of length `len` pointing along `dir_angle` from its centre (x, y).
void Arrow(Canvas& c, const Frame& f, double x, double y, double len, double dir_angle,
           double stroke, Ink ink);

}  // namespace sim::texture_internal
