// Generators of the large surfaces (walls, floors, ceilings, doors) and of the test patterns.
// Amplitudes are albedo deviations at contrast 1; MakeTexture re-centres them on the mean.
#include <algorithm>
#include <cmath>

#include "sim/texture/generators.h"

namespace sim::texture_internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Lattice cells per tile for features of about `feature_m`: an integer, so noise wraps.
int Cells(double period_m, double feature_m) {
  return std::max(1, int(std::lround(period_m / feature_m)));
}

Fbm MakeFbm(uint64_t key, double period_m, double feature_m, int octaves, float gain,
            bool gradient = true) {
  const int cells = Cells(period_m, feature_m);
  return Fbm{key, cells, cells, octaves, gain, gradient};
}

// A random offset in [-amplitude, amplitude] per cell of a regular grid (tiles, panels).
float CellOffset(uint64_t key, double x_m, double y_m, double cell_m, float amplitude) {
  const auto ix = int64_t(std::floor(x_m / cell_m)), iy = int64_t(std::floor(y_m / cell_m));
  return amplitude * (2.0f * ToUnit(Hash2(key, ix, iy)) - 1.0f);
}

// Lines of width `width_m` along both axes every `pitch_m` (the tile period is a multiple).
void PaintGrid(Canvas& c, double pitch_m, double offset_m, double width_m, float albedo) {
  const int lines = int(std::lround(c.period_m() / pitch_m));
  const double p = c.period_m();
  for (int i = 0; i < lines; ++i) {
    const double at = i * pitch_m + offset_m;
    c.Paint(Shape::Rect(at, p / 2, width_m / 2, p), albedo);
    c.Paint(Shape::Rect(p / 2, at, p, width_m / 2), albedo);
  }
}

}  // namespace

void Speckle(Canvas& c, Rng& rng, double per_m2, double r_lo, double r_hi, float a_lo, float a_hi,
             float opacity) {
  const int count = int(per_m2 * c.period_m() * c.period_m());
  const double p = c.period_m();
  for (int i = 0; i < count; ++i) {
    const double x = rng.Uniform(0, p), y = rng.Uniform(0, p), r = rng.Uniform(r_lo, r_hi);
    c.Paint(Shape::Disc(x, y, r), float(rng.Uniform(a_lo, a_hi)), opacity);
  }
}

// plaster: a painted wall. Uneven coats give soft blotches tens of centimetres across and the
// roller a faint millimetre stipple; a few nail holes, dirt spots and scuffs are all a feature
// detector finds. Deliberately weak, as real office walls are.
void GeneratePlaster(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm coats = MakeFbm(SubKey(key, 1), p, 0.8, 5, 0.5f);
  const Fbm stipple = MakeFbm(SubKey(key, 2), p, 0.012, 2, 0.5f, false);
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.68f + 0.03f * coats(u, v) + 0.008f * stipple(u, v);
  });
  Rng rng(SubKey(key, 3));
  Speckle(c, rng, 15, 0.0015, 0.004, 0.3f, 0.5f, 0.8f);
  const int scuffs = int(4 * p * p);
  for (int i = 0; i < scuffs; ++i) {
    const double x = rng.Uniform(0, p), y = rng.Uniform(0, p), a = rng.Uniform(0, kPi);
    c.Paint(Shape::Rect(x, y, rng.Uniform(0.01, 0.04), 0.002, a), 0.4f,
            float(rng.Uniform(0.3, 0.6)));
  }
}

// concrete: grey cloudy base, fine grain, dark air pores and light aggregate specks.
void GenerateConcrete(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm cloud = MakeFbm(SubKey(key, 1), p, 0.5, 5, 0.55f);
  const Fbm grain = MakeFbm(SubKey(key, 2), p, 0.006, 2, 0.5f, false);
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.52f + 0.06f * cloud(u, v) + 0.03f * grain(u, v);
  });
  Rng rng(SubKey(key, 3));
  Speckle(c, rng, 1100, 0.001, 0.0035, 0.15f, 0.3f, 0.9f);  // pores
  Speckle(c, rng, 500, 0.0015, 0.003, 0.65f, 0.78f, 0.7f);  // aggregate
}

// tiles: 0.5 m floor tiles with 6 mm grout, a slightly different shade per tile, terrazzo-like
// chips and faint dirt.
void GenerateTiles(Canvas& c, uint64_t key) {
  const double p = c.period_m(), tile = 0.5;
  const Fbm dirt = MakeFbm(SubKey(key, 1), p, 0.4, 4, 0.5f);
  const Fbm fine = MakeFbm(SubKey(key, 2), p, 0.008, 2, 0.5f);
  const uint64_t shade_key = SubKey(key, 3);
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.42f + CellOffset(shade_key, x, y, tile, 0.05f) + 0.03f * dirt(u, v) +
           0.02f * fine(u, v);
  });
  Rng rng(SubKey(key, 4));
  Speckle(c, rng, 700, 0.0015, 0.0035, 0.2f, 0.3f);
  Speckle(c, rng, 700, 0.0015, 0.003, 0.6f, 0.7f);
  PaintGrid(c, tile, 0, 0.006, 0.25f);
}

// carpet: office carpet tiles: high-frequency fibre noise, centimetre blotches of the pile
// pattern, short flecks of differently dyed yarn and a large soft wear pattern.
void GenerateCarpet(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm wear = MakeFbm(SubKey(key, 1), p, 0.3, 3, 0.5f);
  const Fbm pile = MakeFbm(SubKey(key, 2), p, 0.02, 2, 0.5f);
  const Fbm fibre = MakeFbm(SubKey(key, 3), p, 0.003, 1, 0.5f, false);
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.38f + 0.04f * wear(u, v) + 0.09f * std::tanh(2.5f * pile(u, v)) + 0.07f * fibre(u, v);
  });
  Rng rng(SubKey(key, 4));
  const int flecks = int(2500 * p * p);
  for (int i = 0; i < flecks; ++i) {
    const double x = rng.Uniform(0, p), y = rng.Uniform(0, p), a = rng.Uniform(0, kPi);
    const float albedo = rng.Chance(0.5) ? 0.15f : 0.65f;
    c.Paint(Shape::Rect(x, y, 0.003, 0.0012, a), albedo, 0.8f);
  }
}

// ceiling_tiles: 0.6 m mineral-fibre acoustic tiles in a white T-bar grid, with the dark gap
// along each bar and random pinholes (sub-texel, so they average to a faint grey).
void GenerateCeilingTiles(Canvas& c, uint64_t key) {
  const double p = c.period_m(), tile = 0.6;
  const Fbm stains = MakeFbm(SubKey(key, 1), p, 0.3, 3, 0.5f);
  const Fbm fibre = MakeFbm(SubKey(key, 2), p, 0.004, 1, 0.5f, false);
  const uint64_t shade_key = SubKey(key, 3);
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    return 0.78f + CellOffset(shade_key, x, y, tile, 0.015f) + 0.02f * stains(u, v) +
           0.015f * fibre(u, v);
  });
  Rng rng(SubKey(key, 4));
  Speckle(c, rng, 3000, 0.0008, 0.0018, 0.35f, 0.5f, 0.8f);
  PaintGrid(c, tile, 0, 0.030, 0.5f);   // the shadowed gap either side of the bar
  PaintGrid(c, tile, 0, 0.024, 0.86f);  // the painted bar itself
}

// wood: a door's veneer, grain running along v: growth rings a few centimetres apart, warped
// by low-frequency noise, with narrow dark late wood, fine pore streaks and a slow variation
// of the figure.
void GenerateWood(Canvas& c, uint64_t key) {
  const double p = c.period_m();
  const Fbm warp{SubKey(key, 1), 3, 2, 4, 0.5f, true};
  const Fbm spacing{SubKey(key, 5), 8, 1, 2, 0.5f, true};  // rings vary in width across u
  const Fbm wobble{SubKey(key, 4), 16, 4, 2, 0.5f, true};
  const Fbm figure = MakeFbm(SubKey(key, 2), p, 0.25, 3, 0.5f);
  const Fbm streaks{SubKey(key, 3), Cells(p, 0.004), Cells(p, 0.15), 2, 0.5f, false};
  const int rings = 64;  // rings across the tile: an integer keeps the grain periodic
  const uint64_t ring_key = SubKey(key, 6);
  c.Apply([&](double x, double y, float) {
    const float u = float(x / p), v = float(y / p);
    const float phase =
        float(rings) * u + 3.0f * warp(u, v) + 4.0f * spacing(u, v) + 0.25f * wobble(u, v);
    const float g = 0.5f + 0.5f * std::cos(2.0f * float(kPi) * phase);
    // Narrow dark bands (late wood), each ring with its own darkness.
    const float darkness = 0.55f + 0.45f * ValueNoise(ring_key, phase, 0.0f, rings, 1);
    const float late = darkness * g * g * g * g * g * g;
    return 0.44f - 0.16f * late + 0.035f * streaks(u, v) + 0.05f * figure(u, v);
  });
}

// brick: 230 x 70 mm bricks in running bond with 10 mm mortar, a shade per brick, a rough
// surface and small pits.
void GenerateBrick(Canvas& c, uint64_t key) {
  const double p = c.period_m(), pitch_x = 0.24, pitch_y = 0.08;
  const Fbm mortar = MakeFbm(SubKey(key, 1), p, 0.01, 2, 0.5f);
  c.Apply([&](double x, double y, float) {
    return 0.62f + 0.03f * mortar(float(x / p), float(y / p));
  });
  const int courses = int(std::lround(p / pitch_y)), per_course = int(std::lround(p / pitch_x));
  for (int j = 0; j < courses; ++j) {
    for (int i = 0; i < per_course; ++i) {
      const double cx = (i + 0.5 + 0.5 * (j % 2)) * pitch_x, cy = (j + 0.5) * pitch_y;
      const float shade = 0.36f + 0.07f * (2.0f * ToUnit(Hash2(SubKey(key, 2), i, j)) - 1.0f);
      c.Paint(Shape::Rect(cx, cy, 0.115, 0.035), shade);
    }
  }
  const Fbm rough = MakeFbm(SubKey(key, 3), p, 0.005, 2, 0.5f);
  c.Apply([&](double x, double y, float a) {
    return a * (1.0f + 0.12f * rough(float(x / p), float(y / p)));
  });
  Rng rng(SubKey(key, 4));
  Speckle(c, rng, 400, 0.001, 0.0025, 0.12f, 0.2f, 0.8f);
}

// flat: uniform albedo (skirting, tests).
void GenerateFlat(Canvas& c, uint64_t) {
  c.Apply([](double, double, float) { return 0.5f; });
}

// checker: 0.1 m squares of albedo 0.1 and 0.9, box-filtered analytically per texel.
void GenerateChecker(Canvas& c, uint64_t) {
  const double square = 0.1, half_texel = c.texel_m() / 2;
  // Integral of the +-1 square wave from 0 to x: a triangle wave.
  auto integral = [square](double x) {
    const double r = x - 2 * square * std::floor(x / (2 * square));
    return r < square ? r : 2 * square - r;
  };
  auto filtered = [&](double x) {
    return (integral(x + half_texel) - integral(x - half_texel)) / (2 * half_texel);
  };
  c.Apply([&](double x, double y, float) { return float(0.5 + 0.4 * filtered(x) * filtered(y)); });
}

}  // namespace sim::texture_internal
