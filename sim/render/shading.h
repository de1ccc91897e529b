// Shading of ray hits: textured Lambert surfaces lit by the ceiling panels, or emitters. Hits
// are queued per 4x4 pixel block and shaded together, 16 at a time, so the surface geometry,
// the texture filter, the lighting and the sensor run vectorised over the lanes of a packet
// (AVX2 where the CPU has it, SSE2 otherwise). Every lane gets the same bits as shading it
// alone: the arithmetic and its order are those of the one-hit code, and floating-point
// contraction is off for these files.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "sim/render/lighting.h"
#include "sim/world/world.h"

namespace sim {

namespace texture_internal {
class MipTexture;
}

using Mat34f = Eigen::Matrix<float, 3, 4>;

// Where in the 3-step shutter a ray time falls: steps (a, a + 1) and the blend between them.
inline void ShutterSegment(float time, int& step, float& alpha) {
  step = time < 0.5f ? 0 : 1;
  alpha = time < 0.5f ? time * 2.0f : time * 2.0f - 1.0f;
}

// Everything shading needs, gathered once per view.
struct ShadeContext {
  const World* world;
  const LightGrid* lights;
  const Mat34f* object_from_world;               // [step * movers + k]
  const Eigen::Matrix3f* world_from_object_rot;  // [step * movers + k]
  int movers;
  int steps;
  float pixel_footprint;  // world size of one pixel at unit z-depth [m] (1 / fx)
  // Per material: its texture as a mip texture (null for emitters and other kinds).
  std::vector<const texture_internal::MipTexture*> mip_textures;
};

ShadeContext MakeShadeContext(const World& world, const LightGrid& lights,
                              const Mat34f* object_from_world,
                              const Eigen::Matrix3f* world_from_object_rot, int movers, int steps,
                              float pixel_footprint);

// A ray's hit on a surface. Every mesh is made of planar quads (Mesh::AddQuad), triangles
// 2k and 2k + 1 forming quad k, so (instance, prim / 2) names the planar surface hit.
struct SurfaceHit {
  Vec3f point;
  Vec3f dir;  // the ray direction (z = 1 in the camera, so t is the z-depth)
  float t;
  float time;
  unsigned instance;
  unsigned prim;
  uint64_t Surface() const { return (uint64_t(instance) << 32) | (prim >> 1); }
};

// Lane i of a packet; false for a miss.
bool GetHit(const RTCRayHit16& rh, int i, SurfaceHit& hit);

// The hits of one block, queued and then shaded together.
class ShadeBatch {
 public:
  void Clear() { hits_.clear(), footprints_.clear(); }
  // Queues a hit. footprint_pixels: how many pixels the shading point stands for along each
  // axis (1 when shading once per pixel) sets the texture filter width. Returns its index.
  int Add(const SurfaceHit& hit, float footprint_pixels);
  int size() const { return int(hits_.size()); }
  // Outgoing radiance of every queued hit: radiance[k] for the k-th Add.
  void Shade(const ShadeContext& ctx, float* radiance) const;

 private:
  std::vector<SurfaceHit> hits_;
  std::vector<float> footprints_;
};

// One sample per pixel: the radiance of a packet's 16 lanes, 0 for misses and invalid lanes,
// shaded straight from the rays (a packet on one surface of the static world broadcasts its
// face).
void ShadePacket(const ShadeContext& ctx, const RTCRayHit16& rh, const int* valid, float* radiance);

// Texture footprint of a once-per-pixel shade, in pixels: the mip filter is about two of its
// texels wide, so a 0.7-pixel texel makes the texture's blur match the pixel's own box rather
// than doubling it (1.0 visibly softened walls and cost 10 % of the FAST corners).
constexpr float kPixelShadeFootprint = 0.7f;

// Multisample shading of a block: each pixel's n x n samples are grouped by the surface they
// hit and each surface is shaded once, at the mean of its samples' hit points with a
// pixel-sized texture footprint, weighted by its share of the samples. Edges between surfaces
// keep the full anti-aliasing; a pixel inside one surface costs one texture lookup instead of
// n x n (the mip-mapped texture is already filtered to the pixel). Misses contribute no light.
// hits and valid are pixel-major ([pixel * samples + sample]); radiance gets 16 pixels.
class MultisampleShader {
 public:
  void ShadeBlock(const ShadeContext& ctx, const SurfaceHit* hits, const bool* valid, int samples,
                  float* radiance);

 private:
  struct Group {
    int pixel, request, count;
  };
  ShadeBatch batch_;
  std::vector<Group> groups_;
  std::vector<float> shaded_;
};

}  // namespace sim
