// The texture kinds: one generator per name, each painting a raw base level around the kind's
// nominal mean albedo. MakeTexture (texture.cc) then sets the requested mean and contrast and
// builds the mip pyramid. All generators work in metres at scale 1; `scale` only stretches the
// finished tile, which scales every feature alike and keeps the tile periodic.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/texture/canvas.h"
#include "sim/texture/noise.h"

namespace sim::texture_internal {

using Generator = void (*)(Canvas& canvas, uint64_t key);

struct KindInfo {
  const char* name;
  int size;         // texels per tile side (power of two)
  double period_m;  // tile side at scale 1 [m]
  float mean;       // nominal mean albedo (used when the spec's albedo is 0)
  Generator generate;
};

// All kinds, in the order TextureNames() lists them.
const std::vector<KindInfo>& Kinds();

// Surfaces (generators_surfaces.cc).
void GeneratePlaster(Canvas& canvas, uint64_t key);
void GenerateConcrete(Canvas& canvas, uint64_t key);
void GenerateTiles(Canvas& canvas, uint64_t key);
void GenerateCarpet(Canvas& canvas, uint64_t key);
void GenerateCeilingTiles(Canvas& canvas, uint64_t key);
void GenerateWood(Canvas& canvas, uint64_t key);
void GenerateBrick(Canvas& canvas, uint64_t key);
void GenerateFlat(Canvas& canvas, uint64_t key);
void GenerateChecker(Canvas& canvas, uint64_t key);
// Printed matter (generators_print.cc).
void GeneratePoster(Canvas& canvas, uint64_t key);
void GenerateNoticeboard(Canvas& canvas, uint64_t key);
void GenerateCrate(Canvas& canvas, uint64_t key);

// Scatters discs (about per_m2 per square metre) of radius in [r_lo, r_hi] [m] and albedo in
// [a_lo, a_hi]: pores, grains, chips and flecks.
void Speckle(Canvas& canvas, Rng& rng, double per_m2, double r_lo, double r_hi, float a_lo,
             float a_hi, float opacity = 1.0f);

}  // namespace sim::texture_internal
