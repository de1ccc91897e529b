// An independent renderer of the same world: OpenGL rasterisation in Mesa's off-screen
// software context (OSMesa, llvmpipe). It gives the z-depth and instance id under each pixel
// centre of a pinhole view, to cross-check the Embree ray caster's geometry and camera
// conventions (a shared mistake would have to be made twice, in two unrelated ways), and draws
// bird's-eye overview pictures of a scenario. One context per object: several can live in one
// process; calls on one object must not overlap.
#pragma once

#include <vector>

#include "mmvo/geometry/camera.h"
#include "mmvo/io/image.h"
#include "sim/world/world.h"

namespace sim {

struct RasterTruth {
  mmvo::ImageF depth_m;    // z-depth of the pixel centre [m], 0 = no surface
  mmvo::Image16 instance;  // 0 = static scene, k = mover id (as gt/instance_0)
};

class OsmesaView {
 public:
  // A canvas of width x height pixels; throws std::runtime_error when OSMesa cannot make one.
  OsmesaView(const World& world, std::vector<int> mover_ids, int width, int height);
  ~OsmesaView();
  OsmesaView(const OsmesaView&) = delete;
  OsmesaView& operator=(const OsmesaView&) = delete;

  // Depth and instance ids of the pinhole view `camera` (its size must be the canvas's) placed
  // at world_from_cam (optical frame: x right, y down, z forward), movers at world_from_objects
  // (scenario order).
  RasterTruth Render(const mmvo::PinholeCamera& camera, const Pose3& world_from_cam,
                     const std::vector<Pose3>& world_from_objects);

  // For drawing code (overview pictures): makes this canvas current and clears it to the
  // colour; ReadRgb() returns its RGB pixels, row 0 at the top.
  void Begin(float r, float g, float b);
  std::vector<uint8_t> ReadRgb() const;
  const World& world() const { return world_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const World& world_;
  std::vector<int> mover_ids_;
  int width_, height_;
  void* context_ = nullptr;      // OSMesaContext
  std::vector<uint8_t> canvas_;  // RGBA rows, bottom first: what OSMesa draws into
};

// The OpenGL projection matrix (column-major, as glLoadMatrixd takes it) of a pinhole camera,
// for eye coordinates x right, y up, looking down -z: a point with pixel coordinates (u, v) in
// the camera's convention (pixel (i, j) centred at (i + 0.5, j + 0.5), v down) lands on window
// coordinates (u, height - v). near_m, far_m: clipping depths [m].
std::vector<double> PinholeProjection(const mmvo::PinholeCamera& camera, double near_m,
                                      double far_m);

}  // namespace sim
