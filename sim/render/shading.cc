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
  alignas(64) float local[3][kLanes];  // the same point in its surface's object frame [m]
  alignas(64) float dir[3][kLanes];    // ray direction (z = 1 in the camera)
  alignas(64) float t[kLanes];         // hit distance along dir (the z-depth) [m]
  alignas(64) float footprint_pixels[kLanes];
  alignas(64) float origin[3][kLanes], u_axis[3][kLanes], v_axis[3][kLanes];  // the face's
  alignas(64) float normal[3][kLanes];  // world normal, turned to the ray's side below
  alignas(64) float u[kLanes], v[kLanes], footprint[kLanes];  // texture lookup [m]
  uint32_t material[kLanes];
};

// Lane i's face, material and frames, its world point already set (Shade's scalar part:
// movers are transformed into their object frame for the texture, at the nearest shutter
// step).
void ResolveLane(const ShadeContext& ctx, unsigned instance, unsigned prim, float time,
                 Lanes& lanes, int i) {
  const Face* face;
  Vec3f local(lanes.point[0][i], lanes.point[1][i], lanes.point[2][i]);
  Vec3f normal;
  if (instance == EmbreeScene::kStaticInstance) {
    face = &ctx.world->static_mesh.faces[prim];
    normal = face->normal;
  } else {
    const int k = int(instance) - 1;
    face = &ctx.world->mover_meshes[k].faces[prim];
    int step = 0;
    float alpha = 0;
    if (ctx.steps == 3) ShutterSegment(time, step, alpha);
    // Nearest shutter step for the texture frame: the blur between steps is sub-millimetre.
    const int s = ctx.steps == 3 ? step + (alpha > 0.5f ? 1 : 0) : 0;
    const Mat34f& m = ctx.object_from_world[s * ctx.movers + k];
    local = m.leftCols<3>() * local + m.col(3);
    normal = ctx.world_from_object_rot[s * ctx.movers + k] * face->normal;
  }
  for (int a = 0; a < 3; ++a) {
    lanes.local[a][i] = local[a];
    lanes.origin[a][i] = face->origin[a];
    lanes.u_axis[a][i] = face->u_axis[a], lanes.v_axis[a][i] = face->v_axis[a];
    lanes.normal[a][i] = normal[a];
  }
  lanes.material[i] = face->material;
}

// Eigen's order for a 3-vector dot product: x + (y + z).
inline float Dot3(float ax, float ay, float az, float bx, float by, float bz) {
  return ax * bx + (ay * by + az * bz);
}

// Texture coordinates and filter width, and the normal turned towards the viewer.
[[gnu::target_clones("avx2", "default")]] void SurfaceGeometry(Lanes& l, float pixel_footprint) {
  for (int i = 0; i < kLanes; ++i) {
    const float dx = l.local[0][i] - l.origin[0][i], dy = l.local[1][i] - l.origin[1][i],
                dz = l.local[2][i] - l.origin[2][i];
    l.u[i] = Dot3(dx, dy, dz, l.u_axis[0][i], l.u_axis[1][i], l.u_axis[2][i]);
    l.v[i] = Dot3(dx, dy, dz, l.v_axis[0][i], l.v_axis[1][i], l.v_axis[2][i]);
    const float rx = l.dir[0][i], ry = l.dir[1][i], rz = l.dir[2][i];
    const float dir_norm2 = Dot3(rx, ry, rz, rx, ry, rz);
    const float facing = Dot3(l.normal[0][i], l.normal[1][i], l.normal[2][i], rx, ry, rz);
    const bool back = facing > 0;  // shade the side the ray sees
    l.normal[0][i] = back ? -l.normal[0][i] : l.normal[0][i];
    l.normal[1][i] = back ? -l.normal[1][i] : l.normal[1][i];
    l.normal[2][i] = back ? -l.normal[2][i] : l.normal[2][i];
    // |cos| of the viewing angle, floored so grazing hits do not blur without bound.
    const float cos_view = std::max(std::abs(facing) / std::sqrt(dir_norm2), 0.05f);
    l.footprint[i] =
        l.t[i] * std::sqrt(dir_norm2 / cos_view) * pixel_footprint * l.footprint_pixels[i];
  }
}

// SurfaceGeometry for the lanes of `lanes_on_face` on one face of the static world (local =
// world point); the other lanes keep what they hold.
[[gnu::target_clones("avx2", "default")]] void FaceGeometry(Lanes& l, const Face& face,
                                                            const int32_t* lanes_on_face,
                                                            float pixel_footprint) {
  const float ox = face.origin.x(), oy = face.origin.y(), oz = face.origin.z();
  const float ux = face.u_axis.x(), uy = face.u_axis.y(), uz = face.u_axis.z();
  const float vx = face.v_axis.x(), vy = face.v_axis.y(), vz = face.v_axis.z();
  const float nx = face.normal.x(), ny = face.normal.y(), nz = face.normal.z();
  for (int i = 0; i < kLanes; ++i) {
    const float dx = l.point[0][i] - ox, dy = l.point[1][i] - oy, dz = l.point[2][i] - oz;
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

// Shades lanes [0, count) (count <= kLanes; all kLanes lanes hold a hit, the spare ones
// repeating a real one).
// geometry_done: the lanes' texture coordinates and normals are already set.
void ShadeLanes(const ShadeContext& ctx, Lanes& lanes, int count, bool geometry_done,
                float* radiance) {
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
  if (!geometry_done) SurfaceGeometry(lanes, ctx.pixel_footprint);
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

// Lanes from queued hits (the spare lanes repeat lane 0).
void FillFromHits(const ShadeContext& ctx, const SurfaceHit* hits, const float* footprints,
                  int count, Lanes& lanes) {
  for (int i = 0; i < kLanes; ++i) {
    const SurfaceHit& hit = hits[i < count ? i : 0];
    for (int a = 0; a < 3; ++a) lanes.point[a][i] = hit.point[a], lanes.dir[a][i] = hit.dir[a];
    lanes.t[i] = hit.t;
    lanes.footprint_pixels[i] = footprints[i < count ? i : 0];
    ResolveLane(ctx, hit.instance, hit.prim, hit.time, lanes, i);
  }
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
  FaceGeometry(lanes, face, kAll, ctx.pixel_footprint);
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
    ShadeLanes(ctx, lanes, count, false, radiance + start);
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
  bool hit[kLanes];
  int first_hit = -1;
  for (int i = 0; i < kLanes; ++i) {
    hit[i] = valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (hit[i] && first_hit < 0) first_hit = i;
  }
  std::fill(radiance, radiance + kLanes, 0.0f);
  if (first_hit < 0) return;
  unsigned instance[kLanes], prim[kLanes];
  bool any_mover = false;
  for (int i = 0; i < kLanes; ++i) {
    const int k = hit[i] ? i : first_hit;  // misses repeat a hit and are dropped below
    for (int a = 0; a < 3; ++a) {
      lanes.point[a][i] = lanes.point[a][k], lanes.dir[a][i] = lanes.dir[a][k];
    }
    lanes.t[i] = lanes.t[k];
    instance[i] = rh.hit.instID[0][k], prim[i] = rh.hit.primID[k];
    any_mover |= instance[i] != EmbreeScene::kStaticInstance;
  }
  const bool by_face = !any_mover;
  if (by_face) {
    // Static surfaces only (edges between walls, floor and props): one pass over the lanes
    // per surface, usually two or three, instead of one face look-up per lane.
    bool done[kLanes] = {};
    alignas(64) int32_t on_face[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      if (done[j]) continue;
      const Face& face = ctx.world->static_mesh.faces[prim[j]];
      for (int i = 0; i < kLanes; ++i) {
        on_face[i] = !done[i] && (prim[i] >> 1) == (prim[j] >> 1);
        if (on_face[i]) done[i] = true, lanes.material[i] = face.material;
      }
      FaceGeometry(lanes, face, on_face, ctx.pixel_footprint);
    }
  } else {
    for (int i = 0; i < kLanes; ++i) {
      ResolveLane(ctx, instance[i], prim[i], rh.ray.time[hit[i] ? i : first_hit], lanes, i);
    }
  }
  alignas(64) float shaded[kLanes];
  ShadeLanes(ctx, lanes, kLanes, by_face, shaded);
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
