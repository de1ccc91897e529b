// Generators of printed matter: posters, noticeboards and cardboard crates. They are the
// richly textured surfaces of an office (many corners), so they are built from sharp shapes:
// panels, lettering, text lines, barcodes and markings, all painted with analytic coverage.
#include <algorithm>
#include <cmath>

#include "sim/texture/generators.h"
#include "sim/texture/print_primitives.h"

namespace sim::texture_internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Box {
  double x0, y0, x1, y1;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

// An ink that stands out from `background`: dark on light, light on dark.
Ink Contrasting(Rng& rng, float background, float opacity = 1.0f) {
  const float albedo =
      background > 0.45f ? float(rng.Uniform(0.03, 0.15)) : float(rng.Uniform(0.8, 0.95));
  return {albedo, opacity};
}

float PanelTone(Rng& rng) {
  const float r = rng.Uniform();
  if (r < 0.35f) return float(rng.Uniform(0.04, 0.2));
  if (r < 0.6f) return float(rng.Uniform(0.3, 0.55));
  return float(rng.Uniform(0.75, 0.92));
}

void PosterDiscs(Canvas& c, Rng& rng, const Box& b) {
  const int n = 1 + rng.Int(5);
  for (int i = 0; i < n; ++i) {
    const double x = rng.Uniform(b.x0, b.x1), y = rng.Uniform(b.y0, b.y1);
    const double room = std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y});
    const double r = std::min(room, rng.Uniform(0.01, 0.4 * std::min(b.w(), b.h())));
    if (rng.Chance(0.3)) {
      c.Paint(Shape::Ring(x, y, 0.8 * r, 0.2 * r), PanelTone(rng));
    } else {
      c.Paint(Shape::Disc(x, y, r), PanelTone(rng));
    }
  }
}

void PosterStripes(Canvas& c, Rng& rng, const Box& b, Ink ink) {
  const double bar = rng.Uniform(0.004, 0.025), pitch = bar * rng.Uniform(1.8, 3.0);
  const bool vertical = rng.Chance(0.5);
  const double len = vertical ? b.w() : b.h();
  for (double t = bar; t + bar < len; t += pitch) {
    if (vertical) {
      c.Paint(Shape::Rect(b.x0 + t, (b.y0 + b.y1) / 2, bar / 2, b.h() / 2), ink.albedo);
    } else {
      c.Paint(Shape::Rect((b.x0 + b.x1) / 2, b.y0 + t, b.w() / 2, bar / 2), ink.albedo);
    }
  }
}

// A "photo": overlapping blocks of random tones.
void PosterMosaic(Canvas& c, Rng& rng, const Box& b) {
  const int n = 4 + rng.Int(10);
  for (int i = 0; i < n; ++i) {
    const double x0 = rng.Uniform(b.x0, b.x1), x1 = rng.Uniform(x0, b.x1);
    const double y0 = rng.Uniform(b.y0, b.y1), y1 = rng.Uniform(y0, b.y1);
    c.Paint(Shape::Rect((x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2),
            PanelTone(rng));
  }
}

// One panel of a poster layout: a background block and one kind of content on it.
void PosterPanel(Canvas& c, Rng& rng, const Box& outer) {
  const double m = rng.Uniform(0.006, 0.015);
  const Box b{outer.x0 + m, outer.y0 + m, outer.x1 - m, outer.y1 - m};
  const float tone = PanelTone(rng);
  c.Paint(Shape::Rect((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, b.w() / 2, b.h() / 2), tone);
  const Frame f;
  const double pad = 0.01;
  const float kind = rng.Uniform();
  if (kind < 0.4f) {
    double top = b.y0 + pad;
    if (rng.Chance(0.6)) {
      const double h = std::min(rng.Uniform(0.015, 0.04), 0.3 * b.h());
      Headline(c, rng, f, b.x0 + pad, top + h / 2, b.w() - 2 * pad, h, Contrasting(rng, tone));
      top += 1.6 * h;
    }
    const double h = rng.Uniform(0.004, 0.009);
    TextBlock(c, rng, f, b.x0 + pad, top, b.w() - 2 * pad, b.y1 - pad - top, h,
              Contrasting(rng, tone, float(rng.Uniform(0.6, 0.9))));
  } else if (kind < 0.55f) {
    const double h = std::min(rng.Uniform(0.03, 0.08), 0.4 * b.h());
    const Ink ink = Contrasting(rng, tone);
    for (double y = b.y0 + pad + h / 2; y + h / 2 < b.y1 - pad; y += 1.5 * h) {
      Headline(c, rng, f, b.x0 + pad, y, b.w() - 2 * pad, h, ink);
    }
  } else if (kind < 0.7f) {
    PosterDiscs(c, rng, b);
  } else if (kind < 0.85f) {
    PosterStripes(c, rng, b, Contrasting(rng, tone));
  } else {
    PosterMosaic(c, rng, b);
  }
}

// Guillotine layout: boxes are cut in two until they are panel-sized. The root is the whole
// tile, so the layout wraps seamlessly.
void PosterLayout(Canvas& c, Rng& rng, const Box& b) {
  const double longest = std::max(b.w(), b.h());
  if (longest < 0.12 || (longest < 0.45 && rng.Chance(0.4))) {
    PosterPanel(c, rng, b);
    return;
  }
  const double cut = rng.Uniform(0.3, 0.7);
  if (b.w() >= b.h()) {
    const double x = b.x0 + cut * b.w();
    PosterLayout(c, rng, {b.x0, b.y0, x, b.y1});
    PosterLayout(c, rng, {x, b.y0, b.x1, b.y1});
  } else {
    const double y = b.y0 + cut * b.h();
    PosterLayout(c, rng, {b.x0, b.y0, b.x1, y});
    PosterLayout(c, rng, {b.x0, y, b.x1, b.y1});
  }
}

// A sheet pinned to the noticeboard: shadow, paper, heading, text, sometimes a picture, a pin.
void PinnedSheet(Canvas& c, Rng& rng, double p) {
  static constexpr double kSizes[4][2] = {
      {0.21, 0.297}, {0.297, 0.21}, {0.148, 0.21}, {0.127, 0.076}};
  const auto& size = kSizes[rng.Int(4)];
  const double hw = size[0] / 2, hh = size[1] / 2;
  const double angle = rng.Chance(0.3) ? 0.0 : rng.Uniform(-0.07, 0.07);
  const Frame f{rng.Uniform(0, p), rng.Uniform(0, p), angle};
  const float paper = float(rng.Uniform(0.6, 0.92));
  c.Darken(f.Rect(0.003, 0.004, hw, hh), 0.7f);
  c.Paint(f.Rect(0, 0, hw, hh), paper);
  const double margin = 0.012;
  double top = -hh + margin;
  const Ink ink{float(rng.Uniform(0.05, 0.2)), float(rng.Uniform(0.6, 0.85))};
  if (rng.Chance(0.6)) {
    const double h = rng.Uniform(0.008, 0.016);
    Headline(c, rng, f, -hw + margin, top + h / 2, 2 * (hw - margin), h, {ink.albedo, 1.0f});
    top += 1.8 * h;
  }
  if (rng.Chance(0.3)) {
    const double ph = 0.3 * hh;
    c.Paint(f.Rect(0, top + ph, hw - margin, ph), float(rng.Uniform(0.15, 0.5)));
    top += 2 * ph + 0.008;
  }
  TextBlock(c, rng, f, -hw + margin, top, 2 * (hw - margin), hh - margin - top,
            rng.Uniform(0.003, 0.006), ink);
  static constexpr float kPinTones[4] = {0.2f, 0.35f, 0.6f, 0.8f};
  const double pin_y = -hh + 0.01;
  c.Paint(f.Disc(0, pin_y, 0.0045), kPinTones[rng.Int(4)]);
  c.Paint(f.Disc(-0.0012, pin_y - 0.0012, 0.0012), 0.95f);  // specular highlight
}

// A shipping label: white paper with text and often a barcode.
void CrateLabel(Canvas& c, Rng& rng, double p) {
  const double hw = rng.Uniform(0.04, 0.1), hh = rng.Uniform(0.025, 0.07);
  const Frame f{rng.Uniform(0, p), rng.Uniform(0, p),
                rng.Chance(0.5) ? 0.0 : rng.Uniform(-0.1, 0.1)};
  c.Paint(f.Rect(0, 0, hw, hh), float(rng.Uniform(0.82, 0.92)));
  const Ink ink{0.06f, 0.8f};
  const double margin = 0.006;
  double bottom = hh - margin;
  if (rng.Chance(0.6)) {
    const double bh = std::min(0.02, hh);
    Barcode(c, rng, f, -hw + margin, bottom - bh, 2 * (hw - margin), bh, {0.05f, 1.0f});
    bottom -= bh + 0.004;
  }
  TextBlock(c, rng, f, -hw + margin, -hh + margin, 2 * (hw - margin), bottom - (-hh + margin),
            rng.Uniform(0.003, 0.005), ink);
}

// Printed or hand-drawn markings on cardboard: handling symbols, stencils, marker strokes.
void CrateMarking(Canvas& c, Rng& rng, double p) {
  const Frame f{rng.Uniform(0, p), rng.Uniform(0, p), 0.0};
  const Ink ink{float(rng.Uniform(0.06, 0.2)), float(rng.Uniform(0.85, 1.0))};
  const float kind = rng.Uniform();
  if (kind < 0.3f) {  // "this way up": a pair of arrows in a frame
    const double len = rng.Uniform(0.04, 0.08), stroke = 0.18 * len;
    Arrow(c, f, -0.3 * len, 0, len, -kPi / 2, stroke, ink);
    Arrow(c, f, 0.3 * len, 0, len, -kPi / 2, stroke, ink);
    c.Paint(f.Rect(0, 0.6 * len, 0.7 * len, 0.5 * stroke), ink.albedo, ink.opacity);
  } else if (kind < 0.45f) {  // "fragile": a glass, a bowl on a stem
    const double r = rng.Uniform(0.015, 0.03);
    c.Paint(f.Ring(0, 0, r, 0.15 * r), ink.albedo, ink.opacity);
    c.Paint(f.Rect(0, 1.6 * r, 0.12 * r, 0.7 * r), ink.albedo, ink.opacity);
    c.Paint(f.Rect(0, 2.3 * r, 0.6 * r, 0.12 * r), ink.albedo, ink.opacity);
  } else if (kind < 0.75f) {  // stencilled lettering
    const double h = rng.Uniform(0.02, 0.06);
    const int lines = 1 + rng.Int(3);
    for (int i = 0; i < lines; ++i)
      Headline(c, rng, f, 0, i * 1.5 * h, rng.Uniform(0.1, 0.35), h, ink);
  } else {  // marker strokes
    const int strokes = 2 + rng.Int(4);
    for (int i = 0; i < strokes; ++i) {
      const double len = rng.Uniform(0.03, 0.12);
      c.Paint(f.Rect(rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05), len / 2, 0.0014,
                     rng.Uniform(0, kPi)),
              0.06f, 0.9f);
    }
  }
}

}  // namespace

// poster: printed posters and flyers covering the tile: a guillotine layout of panels with
// headlines, text columns, discs, stripes and photo-like mosaics. High contrast, many corners.
void GeneratePoster(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm tint = Fbm{SubKey(key, 1), 8, 8, 3, 0.5f, true};
  c.Apply(
      [&](double x, double y, float) { return 0.86f + 0.03f * tint(float(x / p), float(y / p)); });
  Rng rng(SubKey(key, 2));
  PosterLayout(c, rng, {0, 0, p, p});
}

// noticeboard: cork (brown, granular) with pinned sheets of paper of various sizes, shades and
// slight rotations, each with a heading, text lines, sometimes a picture, and a pin.
void GenerateNoticeboard(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm blotch{SubKey(key, 1), 10, 10, 3, 0.5f, true};
  const Fbm grain{SubKey(key, 2), int(p / 0.004), int(p / 0.004), 2, 0.5f, false};
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.40f + 0.03f * blotch(u, v) + 0.05f * grain(u, v);
  });
  Rng rng(SubKey(key, 3));
  Speckle(c, rng, 2500, 0.0008, 0.002, 0.22f, 0.3f, 0.8f);
  Speckle(c, rng, 1500, 0.0008, 0.002, 0.5f, 0.55f, 0.8f);
  const int sheets = int(12 * p * p);
  for (int i = 0; i < sheets; ++i) PinnedSheet(c, rng, p);
}

// crate: corrugated cardboard (fibrous brown) with packing tape bands, shipping labels with
// text and barcodes, handling symbols, stencilled lettering and marker strokes.
void GenerateCrate(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm blotch{SubKey(key, 1), 14, 14, 3, 0.5f, true};
  const Fbm fibre{SubKey(key, 2), int(p / 0.004), int(p / 0.02), 2, 0.5f, false};
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.48f + 0.04f * blotch(u, v) + 0.03f * fibre(u, v);
  });
  Rng rng(SubKey(key, 3));
  for (int i = 0; i < 4; ++i) {  // tape: bands across the whole tile
    const double at = rng.Uniform(0, p), half = 0.024;
    const float tone = rng.Chance(0.7) ? 0.6f : 0.82f;
    c.Paint(i % 2 ? Shape::Rect(at, p / 2, half, p) : Shape::Rect(p / 2, at, p, half), tone);
  }
  const int labels = int(10 * p * p), markings = int(25 * p * p);
  for (int i = 0; i < labels; ++i) CrateLabel(c, rng, p);
  for (int i = 0; i < markings; ++i) CrateMarking(c, rng, p);
}

}  // namespace sim::texture_internal
