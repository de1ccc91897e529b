#include "sim/render/shading.h"

#include <algorithm>
#include <cmath>

#include "sim/render/embree_scene.h"
#include "sim/texture/mip_texture.h"

namespace sim {
namespace {

using texture_internal::MipTexture;
constexpr int kLanes = MipTexture::kLanes;
static_assert(kLanes == LightGrid::kBatchLanes);

// One block of hits as lanes (structure of arrays), from the hit to what the texture and the
// lighting need.
struct Lanes {
  alignas(64) float point[3][kLanes];  // world hit point [m]
  alignas(64) float dir[3][kLanes];    // ray direction (z = 1 in the camera)
  alignas(64) float t[kLanes];         // hit distance along dir (the z-depth) [m]
  alignas(64) float footprint_pixels[kLanes];
  alignas(64) float normal[3][kLanes];  // world normal, turned to the ray's side below
  alignas(64) float u[kLanes], v[kLanes], footprint[kLanes];  // texture lookup [m]
  uint32_t material[kLanes];
};

// Eigen's order for a 3-vector dot product: x + (y + z).
inline float Dot3(float ax, float ay, float az, float bx, float by, float bz) {
  return ax * bx + (ay * by + az * bz);
}

// One planar surface as the lanes on it see it: its face (texture frame in its object's
// frame), its world normal, and for a mover the object-from-world transform at the lanes'
// shutter step (null for the static world).
struct SurfaceFrame {
  const Face* face;
  Vec3f world_normal;
  const Mat34f* object_from_world;
};

// Eigen's order for m.leftCols<3>() * p + m.col(3), row r.
inline float TransformRow(const Mat34f& m, int r, float x, float y, float z) {
  return (m(r, 0) * x + (m(r, 1) * y + m(r, 2) * z)) + m(r, 3);
}

// Texture coordinates and filter width, and the normal turned towards the viewer, for the
// lanes of `lanes_on_face`, all on one surface; the other lanes keep what they hold.
template <bool kMover>
[[gnu::always_inline]] inline void SurfaceLanes(Lanes& l, const SurfaceFrame& surface,
                                                const int32_t* lanes_on_face,
                                                float pixel_footprint) {
  const Face& face = *surface.face;
  const Mat34f& m = kMover ? *surface.object_from_world : Mat34f::Zero();
  const float ox = face.origin.x(), oy = face.origin.y(), oz = face.origin.z();
  const float ux = face.u_axis.x(), uy = face.u_axis.y(), uz = face.u_axis.z();
  const float vx = face.v_axis.x(), vy = face.v_axis.y(), vz = face.v_axis.z();
  const float nx = surface.world_normal.x(), ny = surface.world_normal.y(),
              nz = surface.world_normal.z();
  for (int i = 0; i < kLanes; ++i) {
    const float px = l.point[0][i], py = l.point[1][i], pz = l.point[2][i];
    const float lx = kMover ? TransformRow(m, 0, px, py, pz) : px;
    const float ly = kMover ? TransformRow(m, 1, px, py, pz) : py;
    const float lz = kMover ? TransformRow(m, 2, px, py, pz) : pz;
    const float dx = lx - ox, dy = ly - oy, dz = lz - oz;
    const float u = Dot3(dx, dy, dz, ux, uy, uz);
    const float v = Dot3(dx, dy, dz, vx, vy, vz);
    const float rx = l.dir[0][i], ry = l.dir[1][i], rz = l.dir[2][i];
    const float dir_norm2 = Dot3(rx, ry, rz, rx, ry, rz);
    const float facing = Dot3(nx, ny, nz, rx, ry, rz);
    const bool back = facing > 0;
    const float cos_view = std::max(std::abs(facing) / std::sqrt(dir_norm2), 0.05f);
    const float footprint =
        l.t[i] * std::sqrt(dir_norm2 / cos_view) * pixel_footprint * l.footprint_pixels[i];
    const bool on = lanes_on_face[i] != 0;
    l.u[i] = on ? u : l.u[i];
    l.v[i] = on ? v : l.v[i];
    l.footprint[i] = on ? footprint : l.footprint[i];
    l.normal[0][i] = on ? (back ? -nx : nx) : l.normal[0][i];
    l.normal[1][i] = on ? (back ? -ny : ny) : l.normal[1][i];
    l.normal[2][i] = on ? (back ? -nz : nz) : l.normal[2][i];
  }
}

[[gnu::target_clones("avx2", "default")]] void FaceGeometry(Lanes& l, const SurfaceFrame& surface,
                                                            const int32_t* lanes_on_face,
                                                            float pixel_footprint) {
  if (surface.object_from_world) {
    SurfaceLanes<true>(l, surface, lanes_on_face, pixel_footprint);
  } else {
    SurfaceLanes<false>(l, surface, lanes_on_face, pixel_footprint);
  }
}

// Shades lanes [0, count) (count <= kLanes; all kLanes lanes hold a hit, the spare ones
// repeating a real one).
// The lanes' texture coordinates and normals are set (SurfacesOfLanes).
void ShadeLanes(const ShadeContext& ctx, Lanes& lanes, int count, float* radiance) {
  const MipTexture* textures[kLanes];
  const MipTexture* any_texture = nullptr;
  for (int i = 0; i < kLanes; ++i) {
    textures[i] = ctx.mip_textures[lanes.material[i]];
    any_texture = textures[i] ? textures[i] : any_texture;
  }
  const std::vector<Material>& materials = ctx.world->materials;
  if (!any_texture) {  // emitters only
    for (int i = 0; i < count; ++i) radiance[i] = materials[lanes.material[i]].emission;
    return;
  }
  // Lanes without a mip texture read any other one and are replaced below.
  bool all_mip = true;
  for (int i = 0; i < kLanes; ++i) {
    all_mip &= textures[i] != nullptr;
    textures[i] = textures[i] ? textures[i] : any_texture;
  }
  alignas(64) float albedo[kLanes], irradiance[kLanes];
  MipTexture::SampleLanes(textures, lanes.u, lanes.v, lanes.footprint, albedo);
  const float* const point[3] = {lanes.point[0], lanes.point[1], lanes.point[2]};
  const float* const normal[3] = {lanes.normal[0], lanes.normal[1], lanes.normal[2]};
  ctx.lights->IrradianceBatch(point, normal, irradiance);
  if (all_mip) {
    for (int i = 0; i < count; ++i) radiance[i] = albedo[i] * irradiance[i];
    return;
  }
  for (int i = 0; i < count; ++i) {
    const Material& material = materials[lanes.material[i]];
    if (!material.texture) {
      radiance[i] = material.emission;
      continue;
    }
    const float a = ctx.mip_textures[lanes.material[i]]
                        ? albedo[i]
                        : material.texture->Sample(lanes.u[i], lanes.v[i], lanes.footprint[i]);
    radiance[i] = a * irradiance[i];
  }
}

// Shade's nearest shutter step for a mover's texture frame (the blur between steps is
// sub-millimetre).
inline int TextureStep(const ShadeContext& ctx, float time) {
  if (ctx.steps != 3) return 0;
  int step = 0;
  float alpha = 0;
  ShutterSegment(time, step, alpha);
  return step + (alpha > 0.5f ? 1 : 0);
}

// The texture coordinates, filter widths and normals of lanes whose points, directions, t and
// footprints are set: one pass over the lanes per surface (a planar quad of the static world
// or of a mover at one shutter step), usually one to three per packet.
[[gnu::target_clones("avx2", "default")]] void SurfacesOfLanes(const ShadeContext& ctx,
                                                               const unsigned* instance,
                                                               const unsigned* prim,
                                                               const float* time, Lanes& lanes) {
  uint64_t key[kLanes];  // the surface: instance, quad and texture step
  for (int i = 0; i < kLanes; ++i) {
    const bool mover = instance[i] != EmbreeScene::kStaticInstance;
    key[i] = uint64_t(instance[i]) << 40 | uint64_t(mover ? TextureStep(ctx, time[i]) : 0) << 32 |
             (prim[i] >> 1);
  }
  alignas(64) int32_t done[kLanes] = {}, on_face[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    if (done[j]) continue;
    SurfaceFrame surface;
    if (instance[j] == EmbreeScene::kStaticInstance) {
      surface.face = &ctx.world->static_mesh.faces[prim[j]];
      surface.world_normal = surface.face->normal;
      surface.object_from_world = nullptr;
    } else {
      const int k = int(instance[j]) - 1;
      const int s = TextureStep(ctx, time[j]);
      surface.face = &ctx.world->mover_meshes[k].faces[prim[j]];
      surface.world_normal = ctx.world_from_object_rot[s * ctx.movers + k] * surface.face->normal;
      surface.object_from_world = &ctx.object_from_world[s * ctx.movers + k];
    }
    const uint64_t key_j = key[j];
    const uint32_t material = surface.face->material;
    for (int i = 0; i < kLanes; ++i) {
      on_face[i] = (done[i] == 0) & (key[i] == key_j);
      done[i] |= on_face[i];
      lanes.material[i] = on_face[i] ? material : lanes.material[i];
    }
    FaceGeometry(lanes, surface, on_face, ctx.pixel_footprint);
  }
}

// Lanes from queued hits (the spare lanes repeat lane 0).
void FillFromHits(const ShadeContext& ctx, const SurfaceHit* hits, const float* footprints,
                  int count, Lanes& lanes) {
  unsigned instance[kLanes], prim[kLanes];
  float time[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const SurfaceHit& hit = hits[i < count ? i : 0];
    for (int a = 0; a < 3; ++a) lanes.point[a][i] = hit.point[a], lanes.dir[a][i] = hit.dir[a];
    lanes.t[i] = hit.t;
    lanes.footprint_pixels[i] = footprints[i < count ? i : 0];
    instance[i] = hit.instance, prim[i] = hit.prim, time[i] = hit.time;
  }
  SurfacesOfLanes(ctx, instance, prim, time, lanes);
}

// The hit points of a packet whose 16 lanes all hit (GetHit's arithmetic), vectorised.
[[gnu::target_clones("avx2", "default")]] void PacketPoints(const RTCRayHit16& rh, Lanes& lanes) {
  for (int i = 0; i < kLanes; ++i) {
    const float t = rh.ray.tfar[i];
    lanes.t[i] = t;
    lanes.dir[0][i] = rh.ray.dir_x[i], lanes.dir[1][i] = rh.ray.dir_y[i];
    lanes.dir[2][i] = rh.ray.dir_z[i];
    lanes.point[0][i] = rh.ray.org_x[i] + rh.ray.dir_x[i] * t;
    lanes.point[1][i] = rh.ray.org_y[i] + rh.ray.dir_y[i] * t;
    lanes.point[2][i] = rh.ray.org_z[i] + rh.ray.dir_z[i] * t;
    lanes.footprint_pixels[i] = 1.0f;
  }
}

// True when all 16 lanes hit one planar surface of the static world: its face is then the
// same for every lane (a quad's two triangles share it).
bool OneStaticSurface(const RTCRayHit16& rh, const int* valid) {
  const unsigned quad = rh.hit.primID[0] >> 1;
  bool same = true;
  for (int i = 0; i < kLanes; ++i) {
    same &= (valid[i] != 0) & (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) &
            (rh.hit.instID[0][i] == EmbreeScene::kStaticInstance) &
            ((rh.hit.primID[i] >> 1) == quad);
  }
  return same;
}

// A packet on one textured face of the static world: its face and texture are shared.
void ShadeOneFace(const ShadeContext& ctx, const Face& face, const MipTexture& texture,
                  Lanes& lanes, float* radiance) {
  static constexpr int32_t kAll[kLanes] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  FaceGeometry(lanes, SurfaceFrame{&face, face.normal, nullptr}, kAll, ctx.pixel_footprint);
  alignas(64) float albedo[kLanes], irradiance[kLanes];
  texture.SampleBatch(kLanes, lanes.u, lanes.v, lanes.footprint, albedo);
  const float* const point[3] = {lanes.point[0], lanes.point[1], lanes.point[2]};
  const float* const normal[3] = {lanes.normal[0], lanes.normal[1], lanes.normal[2]};
  ctx.lights->IrradianceBatch(point, normal, irradiance);
  for (int i = 0; i < kLanes; ++i) radiance[i] = albedo[i] * irradiance[i];
}

}  // namespace

ShadeContext MakeShadeContext(const World& world, const LightGrid& lights,
                              const Mat34f* object_from_world,
                              const Eigen::Matrix3f* world_from_object_rot, int movers, int steps,
                              float pixel_footprint) {
  ShadeContext ctx{&world, &lights, object_from_world, world_from_object_rot,
                   movers, steps,   pixel_footprint,   {}};
  for (const Material& material : world.materials) {
    ctx.mip_textures.push_back(dynamic_cast<const MipTexture*>(material.texture.get()));
  }
  return ctx;
}

bool GetHit(const RTCRayHit16& rh, int i, SurfaceHit& hit) {
  if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) return false;
  hit.dir = Vec3f(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
  hit.t = rh.ray.tfar[i];
  hit.point = Vec3f(rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]) + hit.dir * hit.t;
  hit.time = rh.ray.time[i];
  hit.instance = rh.hit.instID[0][i];
  hit.prim = rh.hit.primID[i];
  return true;
}

int ShadeBatch::Add(const SurfaceHit& hit, float footprint_pixels) {
  hits_.push_back(hit);
  footprints_.push_back(footprint_pixels);
  return int(hits_.size()) - 1;
}

void ShadeBatch::Shade(const ShadeContext& ctx, float* radiance) const {
  Lanes lanes;
  for (int start = 0; start < size(); start += kLanes) {
    const int count = std::min(kLanes, size() - start);
    FillFromHits(ctx, &hits_[start], &footprints_[start], count, lanes);
    ShadeLanes(ctx, lanes, count, radiance + start);
  }
}

[[gnu::target_clones("avx2", "default")]] void ShadePacket(const ShadeContext& ctx,
                                                           const RTCRayHit16& rh, const int* valid,
                                                           float* radiance) {
  Lanes lanes;
  PacketPoints(rh, lanes);
  if (OneStaticSurface(rh, valid)) {
    const Face& face = ctx.world->static_mesh.faces[rh.hit.primID[0]];
    if (const MipTexture* texture = ctx.mip_textures[face.material]) {
      ShadeOneFace(ctx, face, *texture, lanes, radiance);
      return;
    }
  }
  alignas(64) int32_t hit[kLanes];
  int32_t hits = 0;
  for (int i = 0; i < kLanes; ++i) {
    hit[i] = (valid[i] != 0) & (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID);
    hits += hit[i];
  }
  std::fill(radiance, radiance + kLanes, 0.0f);
  if (hits == 0) return;
  unsigned instance[kLanes], prim[kLanes];
  float time[kLanes];
  std::copy(rh.hit.instID[0], rh.hit.instID[0] + kLanes, instance);
  std::copy(rh.hit.primID, rh.hit.primID + kLanes, prim);
  std::copy(rh.ray.time, rh.ray.time + kLanes, time);
  if (hits < kLanes) {
    const int k = int(std::find(hit, hit + kLanes, 1) - hit);
    for (int i = 0; i < kLanes; ++i) {
      if (hit[i]) continue;  // a miss repeats a hit and is dropped below
      for (int a = 0; a < 3; ++a) {
        lanes.point[a][i] = lanes.point[a][k], lanes.dir[a][i] = lanes.dir[a][k];
      }
      lanes.t[i] = lanes.t[k];
      instance[i] = instance[k], prim[i] = prim[k], time[i] = time[k];
    }
  }
  SurfacesOfLanes(ctx, instance, prim, time, lanes);
  alignas(64) float shaded[kLanes];
  ShadeLanes(ctx, lanes, kLanes, shaded);
  for (int i = 0; i < kLanes; ++i) radiance[i] = hit[i] ? shaded[i] : 0.0f;
}

void MultisampleShader::ShadeBlock(const ShadeContext& ctx, const SurfaceHit* hits,
                                   const bool* valid, int samples, float* radiance) {
  batch_.Clear();
  groups_.clear();
  for (int p = 0; p < 16; ++p) {
    const SurfaceHit* h = hits + p * samples;
    const bool* ok = valid + p * samples;
    uint64_t done[64];
    int surfaces = 0;
    for (int s = 0; s < samples; ++s) {
      if (!ok[s]) continue;
      const uint64_t surface = h[s].Surface();
      if (std::find(done, done + surfaces, surface) != done + surfaces) continue;
      done[surfaces++] = surface;
      SurfaceHit mean = h[s];
      int count = 1;
      for (int r = s + 1; r < samples; ++r) {
        if (ok[r] && h[r].Surface() == surface) {
          mean.point += h[r].point, mean.t += h[r].t, ++count;
        }
      }
      mean.point /= float(count);
      mean.t /= float(count);
      groups_.push_back({p, batch_.Add(mean, kPixelShadeFootprint), count});
    }
  }
  shaded_.resize(size_t(batch_.size()));
  batch_.Shade(ctx, shaded_.data());
  std::fill(radiance, radiance + 16, 0.0f);
  for (const Group& g : groups_) radiance[g.pixel] += shaded_[g.request] * g.count;
  for (int p = 0; p < 16; ++p) radiance[p] /= samples;
}

}  // namespace sim
