#include "sim/texture/print_primitives.h"

#include <algorithm>

namespace sim::texture_internal {
namespace {

// One glyph of cap height h in the box [x, x + 0.6 h] x [y - h / 2, y + h / 2].
void Glyph(Canvas& c, const Frame& f, int type, double x, double y, double h, Ink ink) {
  const double t = 0.08 * h;  // half stroke
  const double w = 0.6 * h, mid = x + w / 2, left = x + t, right = x + w - t;
  auto paint = [&](const Shape& s) { c.Paint(s, ink.albedo, ink.opacity); };
  switch (type) {
    case 0:  // I
      paint(f.Rect(mid, y, t, h / 2));
      break;
    case 1:  // O
      paint(f.Ring(mid, y, w / 2 - t, t));
      break;
    case 2:  // H
      paint(f.Rect(left, y, t, h / 2));
      paint(f.Rect(right, y, t, h / 2));
      paint(f.Rect(mid, y, w / 2, t));
      break;
    case 3:  // T
      paint(f.Rect(mid, y - h / 2 + t, w / 2, t));
      paint(f.Rect(mid, y, t, h / 2));
      break;
    case 4:  // E
      paint(f.Rect(left, y, t, h / 2));
      for (double by : {y - h / 2 + t, y, y + h / 2 - t}) paint(f.Rect(mid, by, w / 2, t));
      break;
    case 5:  // L
      paint(f.Rect(left, y, t, h / 2));
      paint(f.Rect(mid, y + h / 2 - t, w / 2, t));
      break;
    case 6:  // X
      paint(f.Rect(mid, y, t, 0.55 * h, 0.5));
      paint(f.Rect(mid, y, t, 0.55 * h, -0.5));
      break;
    default:  // U
      paint(f.Rect(left, y - t, t, h / 2 - t));
      paint(f.Rect(right, y - t, t, h / 2 - t));
      paint(f.Rect(mid, y + h / 2 - t, w / 2, t));
      break;
  }
}

}  // namespace

void TextLine(Canvas& c, Rng& rng, const Frame& f, double x0, double y, double width, double h,
              Ink ink) {
  double x = x0;
  while (true) {
    const double len = h * rng.Uniform(1.5, 7.0);
    if (x + len > x0 + width) break;
    c.Paint(f.Rect(x + len / 2, y, len / 2, h / 2), ink.albedo, ink.opacity);
    // A capital or ascender sticking out above the x-height at some word starts.
    if (rng.Chance(0.35)) {
      c.Paint(f.Rect(x + 0.15 * h, y - 0.6 * h, 0.15 * h, 0.2 * h), ink.albedo, ink.opacity);
    }
    x += len + h * rng.Uniform(0.7, 1.1);
  }
}

void TextBlock(Canvas& c, Rng& rng, const Frame& f, double x0, double y0, double width,
               double height, double h, Ink ink) {
  const double pitch = 1.9 * h;
  for (double y = y0 + h; y + h <= y0 + height; y += pitch) {
    const bool paragraph_end = rng.Chance(0.18);
    const double line_width = paragraph_end ? width * rng.Uniform(0.2, 0.8) : width;
    TextLine(c, rng, f, x0, y, line_width, h, ink);
    if (paragraph_end) y += 0.8 * h;
  }
}

void Headline(Canvas& c, Rng& rng, const Frame& f, double x0, double y, double width, double h,
              Ink ink) {
  const double advance = 0.75 * h;
  double x = x0;
  while (true) {
    const int glyphs = 2 + rng.Int(7);
    if (x + glyphs * advance > x0 + width) break;
    for (int g = 0; g < glyphs; ++g, x += advance) Glyph(c, f, rng.Int(8), x, y, h, ink);
    x += 0.6 * h;
  }
}

void Barcode(Canvas& c, Rng& rng, const Frame& f, double x0, double y0, double width, double height,
             Ink ink) {
  double x = x0;
  while (true) {
    const double bar = rng.Uniform(0.0008, 0.0025), gap = rng.Uniform(0.0008, 0.0025);
    if (x + bar > x0 + width) break;
    c.Paint(f.Rect(x + bar / 2, y0 + height / 2, bar / 2, height / 2), ink.albedo, ink.opacity);
    x += bar + gap;
  }
}

void Arrow(Canvas& c, const Frame& f, double x, double y, double len, double dir_angle,
           double stroke, Ink ink) {
  const double dx = std::cos(dir_angle), dy = std::sin(dir_angle);
  c.Paint(f.Rect(x, y, len / 2, stroke / 2, dir_angle), ink.albedo, ink.opacity);
  // The head: two strokes from the tip, swept back by 40 degrees either side.
  const double tip_x = x + dx * len / 2, tip_y = y + dy * len / 2, arm = 0.3 * len;
  for (double side : {+1.0, -1.0}) {
    const double a = dir_angle + side * (3.14159265358979 - 0.7);
    const double cx = tip_x + std::cos(a) * arm / 2, cy = tip_y + std::sin(a) * arm / 2;
    c.Paint(f.Rect(cx, cy, arm / 2, stroke / 2, a), ink.albedo, ink.opacity);
  }
}

}  // namespace sim::texture_internal
