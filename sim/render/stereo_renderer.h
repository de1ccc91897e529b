// Renders the left and right images of the stereo rig and the left camera's ground truth
// (z-depth and instance id of the ray through each pixel centre). Rays are cast as coherent
// 16-ray packets over 4x4 pixel blocks, tiles in parallel (TBB, in the caller's arena); every
// random number is keyed by (seed, purpose, frame, camera, pixel, sample), so the images do not
// depend on the number of threads.
#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "mmvo/geometry/camera.h"
#include "mmvo/io/image.h"
#include "sim/render/embree_scene.h"
#include "sim/render/lighting.h"
#include "sim/render/sensor.h"
#include "sim/world/world.h"

namespace sim {

// Poses of one frame. Without motion blur only the centre entries are used; with it, index 0 is
// shutter open, 1 the frame time (centre of the exposure), 2 shutter close.
struct FrameState {
  int index = 0;
  Pose3 world_from_cam0[3];
  std::vector<Pose3> world_from_objects[3];  // per mover, in scenario order
};

struct StereoFrame {
  mmvo::Image8 left, right;
  mmvo::Image16 depth_mm;  // left z-depth [mm], 0 = no surface
  mmvo::Image16 instance;  // left instance id, 0 = static scene, k = mover id
};

class StereoRenderer {
 public:
  StereoRenderer(const World& world, const CameraModel& camera, std::vector<int> mover_ids,
                 uint64_t seed);
  ~StereoRenderer();

  StereoFrame Render(const FrameState& state);
  // Baseline for `mmvo bench render`: the same scene and view, one coherent pixel-centre ray per
  // pixel, packets and tiles as Render, no shading. The movers are placed once per frame, as
  // Render does, for both views. Returns the number of rays cast.
  uint64_t CastRawStereo(const FrameState& state);

  mmvo::StereoRig rig() const { return rig_; }
  // Primary rays cast so far by Render (images and ground truth).
  uint64_t rays_cast() const { return rays_cast_; }

 private:
  struct View;
  void RenderView(const View& view, mmvo::Image8& image, StereoFrame* truth);
  void PrepareMovers(const FrameState& state);
  uint64_t CastRaw(const Pose3& world_from_cam);
  // Depth and instance of a packet's pixel-centre rays (the lanes inside the image).
  void StoreTruth(const RTCRayHit16& rh, int bx, int by, StereoFrame& truth) const;
  // The sensor's 8-bit values of a 4x4 block's radiance, stored inside the image.
  void ExposeBlock(const float* radiance, int bx, int by, uint64_t noise_key,
                   mmvo::Image8& image) const;

  const World& world_;
  CameraModel camera_;
  mmvo::StereoRig rig_;
  std::vector<int> mover_ids_;
  uint64_t seed_;
  EmbreeScene scene_;
  LightGrid lights_;
  std::unique_ptr<Sensor> sensor_;  // built once: its tables cost milliseconds
  std::vector<Eigen::Matrix<float, 3, 4>> object_from_world_;  // [step * movers + k]
  std::vector<Eigen::Matrix3f> world_from_object_rot_;         // [step * movers + k]
  std::atomic<uint64_t> rays_cast_{0};
};

}  // namespace sim
