#include "sim/render/stereo_renderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "sim/render/random.h"
#include "sim/render/sensor.h"
#include "sim/render/shading.h"

namespace sim {
namespace {

constexpr int kBlock = 4;  // 4x4 pixels = one 16-ray packet
constexpr int kTile = 16;  // tiles of 16x16 pixels are the parallel work items
constexpr float kMaxDepth_mm = 65535.0f;

Mat34f ToMat34f(const Pose3& pose) { return pose.matrix().topRows<3>().cast<float>(); }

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
      sensor_(std::make_unique<Sensor>(camera)) {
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

// Builds 16-ray packets over a 4x4 pixel block for one sample index of a view.
class PacketMaker {
 public:
  PacketMaker(const CameraModel& camera, const Mat34f* world_from_cam, bool motion_blur,
              uint64_t view_key)
      : width_(camera.width),
        height_(camera.height),
        n_(camera.supersampling),
        cx_(float(camera.cx)),
        cy_(float(camera.cy)),
        inv_fx_(float(1.0 / camera.fx)),
        inv_fy_(float(1.0 / camera.fy)),
        world_from_cam_(world_from_cam),
        motion_blur_(motion_blur),
        view_key_(view_key) {}

  // sample < 0: the pixel-centre ray at the frame time (ground truth, or 1 spp).
  void Make(int bx, int by, int sample, RTCRayHit16& rh, int* valid) const {
    const int samples = n_ * n_;
    const float sx = sample >= 0 ? float(sample % n_) : 0.0f;
    const float sy = sample >= 0 ? float(sample / n_) : 0.0f;
    const float inv_n = 1.0f / float(n_);
    const Mat34f& fixed = world_from_cam_[1];
    for (int i = 0; i < 16; ++i) {
      const int x = bx + (i & 3), y = by + (i >> 2);
      valid[i] = (x < width_ && y < height_) ? -1 : 0;
      float jx = 0.5f, jy = 0.5f, time = 0.5f;
      if (sample >= 0) {
        // One hash per sample gives jitter x, y and the sample time (21 bits each).
        const uint64_t h = Mix64(view_key_ ^ ((uint64_t(y) * width_ + x) << 8 | uint64_t(sample)));
        constexpr float kUnit21 = 1.0f / float(1 << 21);
        jx = (sx + float(h >> 43) * kUnit21) * inv_n;
        jy = (sy + float((h >> 22) & 0x1FFFFF) * kUnit21) * inv_n;
        if (motion_blur_) {  // stratified over the exposure
          time = (sample + float((h >> 1) & 0x1FFFFF) * kUnit21) / samples;
        }
      }
      // Unnormalised direction with z = 1 in the camera: the hit distance is the z-depth.
      const Vec3f d_cam((x + jx - cx_) * inv_fx_, (y + jy - cy_) * inv_fy_, 1.0f);
      const Mat34f blurred = motion_blur_ ? CameraAt(time) : Mat34f();
      const Mat34f& cam = motion_blur_ ? blurred : fixed;
      const Vec3f d = cam.leftCols<3>() * d_cam;
      rh.ray.org_x[i] = cam(0, 3), rh.ray.org_y[i] = cam(1, 3), rh.ray.org_z[i] = cam(2, 3);
      rh.ray.dir_x[i] = d.x(), rh.ray.dir_y[i] = d.y(), rh.ray.dir_z[i] = d.z();
      rh.ray.tnear[i] = 0.0f, rh.ray.tfar[i] = 1e30f;
      rh.ray.time[i] = motion_blur_ ? time : 0.0f;
      rh.ray.mask[i] = 0xFFFFFFFF, rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
  }

 private:
  Mat34f CameraAt(float time) const {
    if (!motion_blur_) return world_from_cam_[1];
    int step;
    float alpha;
    ShutterSegment(time, step, alpha);
    return (1 - alpha) * world_from_cam_[step] + alpha * world_from_cam_[step + 1];
  }

  int width_, height_, n_;
  float cx_, cy_, inv_fx_, inv_fy_;
  const Mat34f* world_from_cam_;
  bool motion_blur_;
  uint64_t view_key_;
};

void Intersect(RTCScene scene, const int* valid, RTCRayHit16& rh) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, scene, &context, &rh);
}

// Tiles of the image in the parallel loop.
struct Tiling {
  int width, height, tiles_x, tiles_y;
  Tiling(int w, int h)
      : width(w), height(h), tiles_x((w + kTile - 1) / kTile), tiles_y((h + kTile - 1) / kTile) {}
  int count() const { return tiles_x * tiles_y; }
  template <typename BlockFn>
  void ForEachBlock(int tile, BlockFn&& fn) const {
    const int tx0 = (tile % tiles_x) * kTile, ty0 = (tile / tiles_x) * kTile;
    for (int by = ty0; by < std::min(ty0 + kTile, height); by += kBlock) {
      for (int bx = tx0; bx < std::min(tx0 + kTile, width); bx += kBlock) fn(bx, by);
    }
  }
};

// A 4x4 block's values (row-major) into an image, clipped at its right and bottom edges.
template <typename T>
void StoreBlock(const T* values, int bx, int by, mmvo::Image<T>& image) {
  const int columns = std::min(4, image.width - bx), rows = std::min(4, image.height - by);
  for (int r = 0; r < rows; ++r) {
    T* row = &image.at(bx, by + r);
    for (int c = 0; c < columns; ++c) row[c] = values[4 * r + c];  // no memmove call for 4
  }
}

}  // namespace

[[gnu::target_clones("avx2", "default")]] void StereoRenderer::StoreTruth(
    const RTCRayHit16& rh, int bx, int by, StereoFrame& truth) const {
  alignas(64) uint16_t depth[16], instance[16];
  for (int i = 0; i < 16; ++i) {
    const bool hit = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    const float depth_mm = hit ? rh.ray.tfar[i] * 1000.0f + 0.5f : 0.0f;
    depth[i] = uint16_t(depth_mm < kMaxDepth_mm ? int(depth_mm) : 0);
  }
  int32_t movers = 0;
  for (int i = 0; i < 16; ++i) {
    movers |= int32_t(rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) &
              int32_t(rh.hit.instID[0][i] != EmbreeScene::kStaticInstance);
  }
  std::fill(instance, instance + 16, uint16_t(0));
  for (int i = 0; movers && i < 16; ++i) {  // most packets see the static world only
    const unsigned inst = rh.hit.instID[0][i];
    const bool mover =
        rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID && inst != EmbreeScene::kStaticInstance;
    instance[i] = uint16_t(mover ? mover_ids_[inst - 1] : 0);
  }
  StoreBlock(depth, bx, by, truth.depth_mm);
  StoreBlock(instance, bx, by, truth.instance);
}

void StereoRenderer::RenderView(const View& view, mmvo::Image8& image, StereoFrame* truth) {
  const int n = camera_.supersampling, samples = n * n;
  const Tiling tiling(camera_.width, camera_.height);
  const ShadeContext ctx =
      MakeShadeContext(world_, lights_, object_from_world_.data(), world_from_object_rot_.data(),
                       int(mover_ids_.size()), scene_.time_steps(), float(1.0 / camera_.fx));
  const uint64_t view_key = HashKey(seed_, uint64_t(view.frame), uint64_t(view.camera));
  const PacketMaker packets(camera_, view.world_from_cam, view.motion_blur,
                            HashKey(view_key, uint64_t(RandomPurpose::kPixelJitter)));
  const uint64_t noise_key = HashKey(view_key, uint64_t(RandomPurpose::kSensorNoise));
  const RTCScene scene = scene_.top();
  // With one sample per pixel and no motion blur the image ray goes through the pixel centre at
  // the frame time and doubles as the ground-truth ray; otherwise ground truth gets its own.
  const bool shared_truth = samples == 1 && !view.motion_blur;
  tbb::parallel_for(0, tiling.count(), [&](int tile) {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    // Per block: every sample's hit, pixel-major ([pixel * samples + sample]).
    // (Multisampling only: at 1 spp the packet is shaded straight from the rays.)
    const size_t queued = samples > 1 ? size_t(16) * samples : 0;
    std::vector<SurfaceHit> hits(queued);
    std::unique_ptr<bool[]> hit_valid(new bool[queued]);
    MultisampleShader multisample;
    uint64_t rays = 0;
    tiling.ForEachBlock(tile, [&](int bx, int by) {
      alignas(64) float radiance[16] = {};
      for (int s = 0; s < samples; ++s) {
        packets.Make(bx, by, shared_truth ? -1 : s, rh, valid);
        Intersect(scene, valid, rh);
        for (int i = 0; i < 16; ++i) rays += valid[i] ? 1 : 0;
        if (truth && shared_truth) StoreTruth(rh, bx, by, *truth);
        if (samples == 1) {
          ShadePacket(ctx, rh, valid, radiance);
        } else {
          for (int i = 0; i < 16; ++i) {
            hit_valid[i * samples + s] = valid[i] && GetHit(rh, i, hits[i * samples + s]);
          }
        }
      }
      if (samples > 1) {
        multisample.ShadeBlock(ctx, hits.data(), hit_valid.get(), samples, radiance);
      }
      if (truth && !shared_truth) {
        packets.Make(bx, by, -1, rh, valid);
        Intersect(scene, valid, rh);
        for (int i = 0; i < 16; ++i) rays += valid[i] ? 1 : 0;
        StoreTruth(rh, bx, by, *truth);
      }
      ExposeBlock(radiance, bx, by, noise_key, image);
    });
    rays_cast_ += rays;
  });
}

void StereoRenderer::ExposeBlock(const float* radiance, int bx, int by, uint64_t noise_key,
                                 mmvo::Image8& image) const {
  alignas(64) uint8_t value[16];
  sensor_->ExposeBlock(radiance, bx, by, noise_key, value);
  StoreBlock(value, bx, by, image);
}

uint64_t StereoRenderer::CastRawStereo(const FrameState& state) {
  PrepareMovers(state);
  return CastRaw(state.world_from_cam0[1]) +
         CastRaw(state.world_from_cam0[1] * rig_.LeftFromRight());
}

uint64_t StereoRenderer::CastRaw(const Pose3& world_from_cam) {
  const Tiling tiling(camera_.width, camera_.height);
  const Mat34f cams[3] = {ToMat34f(world_from_cam), ToMat34f(world_from_cam),
                          ToMat34f(world_from_cam)};
  const PacketMaker packets(camera_, cams, false, 0);
  const RTCScene scene = scene_.top();
  std::atomic<uint64_t> total{0};
  tbb::parallel_for(0, tiling.count(), [&](int tile) {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    uint64_t rays = 0;
    tiling.ForEachBlock(tile, [&](int bx, int by) {
      packets.Make(bx, by, -1, rh, valid);
      Intersect(scene, valid, rh);
      for (int i = 0; i < 16; ++i) rays += valid[i] ? 1 : 0;
    });
    total += rays;
  });
  return total;
}

}  // namespace sim
