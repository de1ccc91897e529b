#include "sim/texture/texture.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "sim/texture/generators.h"
#include "sim/texture/mip_texture.h"

namespace sim {
namespace texture_internal {

// Tile sizes: 1024 texels per side at 2-4 mm each, so a tile spans 2-4 m (little visible
// repetition) and costs 2.8 MB with its pyramid. Periods are multiples of each kind's grid
// (0.5 m floor tiles, 0.6 m ceiling tiles, 0.24 x 0.08 m bricks, 0.2 m checker pairs).
const std::vector<KindInfo>& Kinds() {
  static const std::vector<KindInfo> kinds = {
      {"plaster", 1024, 4.096, 0.68f, GeneratePlaster},
      {"concrete", 1024, 3.072, 0.52f, GenerateConcrete},
      {"tiles", 1024, 3.0, 0.42f, GenerateTiles},
      {"carpet", 1024, 2.048, 0.38f, GenerateCarpet},
      {"ceiling_tiles", 1024, 3.0, 0.78f, GenerateCeilingTiles},
      {"poster", 1024, 2.048, 0.55f, GeneratePoster},
      {"noticeboard", 1024, 2.048, 0.48f, GenerateNoticeboard},
      {"wood", 1024, 2.048, 0.42f, GenerateWood},
      {"crate", 1024, 2.048, 0.5f, GenerateCrate},
      {"brick", 1024, 2.4, 0.40f, GenerateBrick},
      {"flat", 1, 1.0, 0.5f, GenerateFlat},
      {"checker", 1024, 2.0, 0.5f, GenerateChecker},
  };
  return kinds;
}

namespace {

const KindInfo* FindKind(const std::string& name) {
  for (const KindInfo& kind : Kinds()) {
    if (name == kind.name) return &kind;
  }
  return nullptr;
}

void CheckSpec(const TextureSpec& spec) {
  auto fail = [&](const char* what, double value) {
    std::ostringstream msg;
    msg << "texture '" << spec.name << "': " << what << ", got " << value;
    throw std::invalid_argument(msg.str());
  };
  if (!(spec.scale > 0) || !std::isfinite(spec.scale)) fail("scale must be > 0", spec.scale);
  if (!(spec.contrast >= 0) || !std::isfinite(spec.contrast)) {
    fail("contrast must be >= 0", spec.contrast);
  }
  if (!(spec.albedo >= 0 && spec.albedo <= 1)) fail("albedo must be in [0, 1]", spec.albedo);
}

// albedo = clamp(mean + contrast * (mean / raw_mean) * (raw - raw_mean), 0.02, 0.98): the
// generator designs the pattern; a requested mean rescales it as a darker or lighter material
// would (reflectance scales, relative contrast is kept, dark ink does not clip to black); the
// contrast then scales the deviations from that mean. The clamp keeps albedo physical (nothing
// is perfectly black or white) at the cost of a small mean shift at high contrast.
void Normalise(float mean, float contrast, std::vector<float>* texels) {
  double sum = 0;
  for (float a : *texels) sum += a;
  const float raw_mean = float(sum / double(texels->size()));
  const float gain = contrast * mean / std::max(raw_mean, 1e-3f);
  for (float& a : *texels) a = std::clamp(mean + gain * (a - raw_mean), 0.02f, 0.98f);
}

}  // namespace
}  // namespace texture_internal

const std::vector<std::string>& TextureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& kind : texture_internal::Kinds()) out.emplace_back(kind.name);
    return out;
  }();
  return names;
}

bool IsTextureName(const std::string& name) { return texture_internal::FindKind(name); }

std::shared_ptr<const Texture> MakeTexture(const TextureSpec& spec) {
  using namespace texture_internal;
  const KindInfo* kind = FindKind(spec.name);
  if (kind == nullptr) {
    std::string known;
    for (const std::string& name : TextureNames()) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("unknown texture '" + spec.name + "' (known: " + known + ")");
  }
  CheckSpec(spec);
  Canvas canvas(kind->size, kind->period_m);
  kind->generate(canvas, SubKey(HashName(kind->name), spec.seed));
  const float mean = spec.albedo > 0 ? float(spec.albedo) : kind->mean;
  std::vector<float> texels = canvas.TakeTexels();
  Normalise(mean, float(spec.contrast), &texels);
  return std::make_shared<MipTexture>(std::move(texels), kind->size, kind->period_m * spec.scale);
}

}  // namespace sim
