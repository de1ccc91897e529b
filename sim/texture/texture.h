// Procedural textures: named generators, seeded, rendered once into a periodic mip-mapped tile,
// sampled with a footprint so that what reaches a pixel is band-limited (no aliasing at any
// distance). Coordinates are metres on the surface.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/texture/texture_spec.h"

namespace sim {

class Texture {
 public:
  virtual ~Texture() = default;
  // Albedo in [0, 1] at surface coordinates (u, v) [m], averaged over a footprint of about
  // `footprint_m` (the size of the ray's pixel sample on the surface) [m]. Thread-safe.
  virtual float Sample(float u_m, float v_m, float footprint_m) const = 0;
  // Sample at n points: albedo[i] equals Sample(u_m[i], v_m[i], footprint_m[i]) bit for bit.
  // The renderer shades a ray packet at once; this default loops over Sample.
  virtual void SampleBatch(int n, const float* u_m, const float* v_m, const float* footprint_m,
                           float* albedo) const {
    for (int i = 0; i < n; ++i) albedo[i] = Sample(u_m[i], v_m[i], footprint_m[i]);
  }
  // Mean albedo of the whole tile.
  virtual float MeanAlbedo() const = 0;
};

// The names MakeTexture accepts, for validation and docs.
const std::vector<std::string>& TextureNames();
bool IsTextureName(const std::string& name);

// Builds the texture of a spec; the same spec always gives the same texels. Throws
// std::invalid_argument for an unknown name.
std::shared_ptr<const Texture> MakeTexture(const TextureSpec& spec);

}  // namespace sim
