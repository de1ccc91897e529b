#include "sim/render/stereo_renderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "sim/render/random.h"
#include "sim/render/sensor.h"

namespace sim {
namespace {

constexpr int kBlock = 4;  // 4x4 pixels = one 16-ray packet
constexpr int kTile = 16;  // tiles of 16x16 pixels are the parallel work items
constexpr float kMaxDepth_mm = 65535.0f;

using Mat34f = Eigen::Matrix<float, 3, 4>;

Mat34f ToMat34f(const Pose3& pose) { return pose.matrix().topRows<3>().cast<float>(); }

// Where in the 3-step shutter a ray time falls: steps (a, a + 1) and the blend between them.
inline void ShutterSegment(float time, int& step, float& alpha) {
  step = time < 0.5f ? 0 : 1;
  alpha = time < 0.5f ? time * 2.0f : time * 2.0f - 1.0f;
}

}  // namespace

struct StereoRenderer::View {
  int camera = 0;  // 0 = left, 1 = right (noise and jitter streams)
  int frame = 0;
  Mat34f world_from_cam[3];  // per time step
  bool motion_blur = false;
};

StereoRenderer::StereoRenderer(const World& world, const CameraModel& camera,
                               std::vector<int> mover_ids, uint64_t seed)
    : world_(world),
      camera_(camera),
      mover_ids_(std::move(mover_ids)),
      seed_(seed),
      scene_(world, camera.motion_blur ? 3 : 1),
      lights_(world.lights, world.ambient),
      sensor_(std::make_unique<Sensor>(camera, seed)) {
  rig_.left =
      mmvo::PinholeCamera{camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy};
  rig_.baseline_m = camera.baseline_m;
}

StereoRenderer::~StereoRenderer() = default;

void StereoRenderer::PrepareMovers(const FrameState& state) {
  const int steps = scene_.time_steps();
  const size_t n = mover_ids_.size();
  std::vector<std::vector<Pose3>> per_step(steps);
  object_from_world_.resize(steps * n);
  world_from_object_rot_.resize(steps * n);
  for (int s = 0; s < steps; ++s) {
    // Without blur the single step is the frame centre (index 1 of FrameState).
    const std::vector<Pose3>& poses = state.world_from_objects[steps == 1 ? 1 : s];
    per_step[s] = poses;
    for (size_t k = 0; k < n; ++k) {
      object_from_world_[s * n + k] = ToMat34f(poses[k].inverse());
      world_from_object_rot_[s * n + k] = poses[k].linear().cast<float>();
    }
  }
  scene_.SetMoverPoses(per_step);
}

StereoFrame StereoRenderer::Render(const FrameState& state) {
  PrepareMovers(state);
  StereoFrame frame;
  frame.left = mmvo::Image8(camera_.width, camera_.height);
  frame.right = mmvo::Image8(camera_.width, camera_.height);
  frame.depth_mm = mmvo::Image16(camera_.width, camera_.height);
  frame.instance = mmvo::Image16(camera_.width, camera_.height);
  const Pose3 cam0_from_cam1 = rig_.LeftFromRight();
  for (int c = 0; c < 2; ++c) {
    View view;
    view.camera = c;
    view.frame = state.index;
    view.motion_blur = camera_.motion_blur;
    for (int s = 0; s < 3; ++s) {
      const Pose3 world_from_cam =
          c == 0 ? state.world_from_cam0[s] : state.world_from_cam0[s] * cam0_from_cam1;
      view.world_from_cam[s] = ToMat34f(world_from_cam);
    }
    RenderView(view, c == 0 ? frame.left : frame.right, c == 0 ? &frame : nullptr);
  }
  return frame;
}

namespace {

// Everything a tile needs to shade hits, gathered once per view.
struct ShadeContext {
  const World* world;
  const LightGrid* lights;
  const Mat34f* object_from_world;
  const Eigen::Matrix3f* world_from_object_rot;
  int movers;
  int steps;
  float footprint_scale;  // world size of one sample at unit distance [m]
};

float Shade(const ShadeContext& ctx, const RTCRayHit16& rh, int i) {
  const unsigned instance = rh.hit.instID[0][i];
  if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) return 0.0f;
  const Vec3f dir(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
  const Vec3f point =
      Vec3f(rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]) + dir * rh.ray.tfar[i];
  const Face* face;
  Vec3f local = point;
  Vec3f normal;
  if (instance == EmbreeScene::kStaticInstance) {
    face = &ctx.world->static_mesh.faces[rh.hit.primID[i]];
    normal = face->normal;
  } else {
    const int k = int(instance) - 1;
    face = &ctx.world->mover_meshes[k].faces[rh.hit.primID[i]];
    int step = 0;
    float alpha = 0;
    if (ctx.steps == 3) ShutterSegment(rh.ray.time[i], step, alpha);
    // Nearest shutter step for the texture frame: the blur between steps is sub-millimetre.
    const int s = ctx.steps == 3 ? step + (alpha > 0.5f ? 1 : 0) : 0;
    const Mat34f& m = ctx.object_from_world[s * ctx.movers + k];
    local = m.leftCols<3>() * point + m.col(3);
    normal = ctx.world_from_object_rot[s * ctx.movers + k] * face->normal;
  }
  const Material& material = ctx.world->materials[face->material];
  if (!material.texture) return material.emission;
  const Vec3f d = local - face->origin;
  const float dir_norm = dir.norm();
  float cos_view = normal.dot(dir) / dir_norm;
  if (cos_view > 0) normal = -normal;  // shade the side the ray sees
  cos_view = std::max(std::abs(cos_view), 0.05f);
  const float footprint = rh.ray.tfar[i] * dir_norm * ctx.footprint_scale / std::sqrt(cos_view);
  const float albedo =
      material.texture->Sample(d.dot(face->u_axis), d.dot(face->v_axis), footprint);
  return albedo * ctx.lights->Irradiance(point, normal);
}

}  // namespace

void StereoRenderer::RenderView(const View& view, mmvo::Image8& image, StereoFrame* truth) {
  const int n = camera_.supersampling;
  const int samples = n * n;
  const int width = camera_.width, height = camera_.height;
  const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
  const ShadeContext ctx{&world_,
                         &lights_,
                         object_from_world_.data(),
                         world_from_object_rot_.data(),
                         int(mover_ids_.size()),
                         scene_.time_steps(),
                         float(1.0 / (camera_.fx * n))};
  const Sensor& sensor = *sensor_;
  const RTCScene scene = scene_.top();
  const uint64_t view_key = HashKey(seed_, uint64_t(view.frame), uint64_t(view.camera));
  // With one sample per pixel the image ray goes through the pixel centre and doubles as the
  // ground-truth ray; with more, ground truth gets its own centre ray.
  const bool separate_truth = truth && samples > 1;

  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    const int tx0 = (tile % tiles_x) * kTile, ty0 = (tile / tiles_x) * kTile;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    float radiance[16];
    uint64_t rays = 0;
    for (int by = ty0; by < std::min(ty0 + kTile, height); by += kBlock) {
      for (int bx = tx0; bx < std::min(tx0 + kTile, width); bx += kBlock) {
        std::fill(radiance, radiance + 16, 0.0f);
        for (int s = 0; s <= samples; ++s) {
          const bool truth_pass = s == samples;
          if (truth_pass && !separate_truth) break;
          RTCIntersectContext context;
          rtcInitIntersectContext(&context);
          context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
          for (int i = 0; i < 16; ++i) {
            const int x = bx + (i & 3), y = by + (i >> 2);
            valid[i] = (x < width && y < height) ? -1 : 0;
            float jx = 0.5f, jy = 0.5f, time = 0.5f;
            if (!truth_pass && samples > 1) {
              const uint64_t h = HashKey(view_key, uint64_t(RandomPurpose::kPixelJitter),
                                         uint64_t(y) * width + x, uint64_t(s));
              jx = ((s % n) + UnitFloat(h)) / n;
              jy = ((s / n) + UnitFloat(Mix64(h))) / n;
            }
            if (!truth_pass && view.motion_blur) {
              const uint64_t h = HashKey(view_key, uint64_t(RandomPurpose::kSampleTime),
                                         uint64_t(y) * width + x, uint64_t(s));
              time = (s + UnitFloat(h)) / samples;  // stratified over the exposure
            }
            Mat34f cam;
            if (view.motion_blur) {
              int step;
              float alpha;
              ShutterSegment(time, step, alpha);
              cam = (1 - alpha) * view.world_from_cam[step] + alpha * view.world_from_cam[step + 1];
            } else {
              cam = view.world_from_cam[1];
            }
            // Unnormalised direction with z = 1 in the camera: the hit distance is the z-depth.
            const Vec3f d_cam(float((x + jx - camera_.cx) / camera_.fx),
                              float((y + jy - camera_.cy) / camera_.fy), 1.0f);
            const Vec3f d = cam.leftCols<3>() * d_cam;
            rh.ray.org_x[i] = cam(0, 3), rh.ray.org_y[i] = cam(1, 3), rh.ray.org_z[i] = cam(2, 3);
            rh.ray.dir_x[i] = d.x(), rh.ray.dir_y[i] = d.y(), rh.ray.dir_z[i] = d.z();
            rh.ray.tnear[i] = 0.0f;
            rh.ray.tfar[i] = 1e30f;
            rh.ray.time[i] = view.motion_blur ? time : 0.0f;
            rh.ray.mask[i] = 0xFFFFFFFF;
            rh.ray.flags[i] = 0;
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
          }
          rtcIntersect16(valid, scene, &context, &rh);
          for (int i = 0; i < 16; ++i) {
            if (!valid[i]) continue;
            ++rays;
            const int x = bx + (i & 3), y = by + (i >> 2);
            if (!truth_pass) radiance[i] += Shade(ctx, rh, i);
            if (truth && (truth_pass || !separate_truth)) {
              const bool hit = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
              const float depth_mm = hit ? rh.ray.tfar[i] * 1000.0f : 0.0f;
              truth->depth_mm.at(x, y) =
                  uint16_t(depth_mm < kMaxDepth_mm ? std::lround(depth_mm) : 0);
              const unsigned inst = rh.hit.instID[0][i];
              truth->instance.at(x, y) =
                  uint16_t(hit && inst != EmbreeScene::kStaticInstance ? mover_ids_[inst - 1] : 0);
            }
          }
        }
        for (int i = 0; i < 16; ++i) {
          const int x = bx + (i & 3), y = by + (i >> 2);
          if (x < width && y < height) {
            image.at(x, y) = sensor.Expose(radiance[i] / samples, x, y, view_key);
          }
        }
      }
    }
    rays_cast_ += rays;
  });
}

uint64_t StereoRenderer::CastRaw(const Pose3& world_from_cam, const FrameState& state) {
  PrepareMovers(state);
  const int width = camera_.width, height = camera_.height;
  const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
  const Mat34f cam = ToMat34f(world_from_cam);
  const RTCScene scene = scene_.top();
  std::atomic<uint64_t> total{0};
  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    const int tx0 = (tile % tiles_x) * kTile, ty0 = (tile / tiles_x) * kTile;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    uint64_t rays = 0, hits = 0;
    for (int by = ty0; by < std::min(ty0 + kTile, height); by += kBlock) {
      for (int bx = tx0; bx < std::min(tx0 + kTile, width); bx += kBlock) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int i = 0; i < 16; ++i) {
          const int x = bx + (i & 3), y = by + (i >> 2);
          valid[i] = (x < width && y < height) ? -1 : 0;
          const Vec3f d =
              cam.leftCols<3>() * Vec3f(float((x + 0.5 - camera_.cx) / camera_.fx),
                                        float((y + 0.5 - camera_.cy) / camera_.fy), 1.0f);
          rh.ray.org_x[i] = cam(0, 3), rh.ray.org_y[i] = cam(1, 3), rh.ray.org_z[i] = cam(2, 3);
          rh.ray.dir_x[i] = d.x(), rh.ray.dir_y[i] = d.y(), rh.ray.dir_z[i] = d.z();
          rh.ray.tnear[i] = 0.0f, rh.ray.tfar[i] = 1e30f, rh.ray.time[i] = 0.0f;
          rh.ray.mask[i] = 0xFFFFFFFF, rh.ray.flags[i] = 0;
          rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &rh);
        for (int i = 0; i < 16; ++i) {
          rays += valid[i] ? 1 : 0;
          hits += (valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) ? 1 : 0;
        }
      }
    }
    total += rays + 0 * hits;
  });
  return total;
}

}  // namespace sim
