// The OSMesa rasteriser against analytic answers: the projection matrix, and the walls of a
// straight corridor (the cross-check against Embree is tested in sim/dataset).
#include "sim/raster/osmesa_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

TEST(PinholeProjection, PutsPixelCentresWhereTheCameraProjects) {
  const mmvo::PinholeCamera camera{640, 480, 400, 410, 317.3, 242.1};
  const std::vector<double> m = PinholeProjection(camera, 0.1, 100);
  const Eigen::Map<const Eigen::Matrix4d> p(m.data());
  for (const Vec3& point : {Vec3(0.3, -0.2, 2.0), Vec3(-1.0, 0.7, 5.5)}) {
    const Vec2 uv = camera.Project(point);
    const Eigen::Vector4d clip = p * Eigen::Vector4d(point.x(), -point.y(), -point.z(), 1);
    const double window_x = (clip.x() / clip.w() + 1) / 2 * camera.width;
    const double window_y = (clip.y() / clip.w() + 1) / 2 * camera.height;
    EXPECT_NEAR(window_x, uv.x(), 1e-9);
    EXPECT_NEAR(window_y, camera.height - uv.y(), 1e-9);
    EXPECT_NEAR((clip.z() / clip.w() + 1) / 2, (100 / (100 - 0.1)) * (1 - 0.1 / point.z()), 1e-9)
        << "window depth of the standard perspective";
  }
}

// z-depth of the ray through pixel (x, y) to the corridor [0, length] x [-w/2, w/2] x [0, h],
// and whether it hits a wall far enough from an edge to be unambiguous.
bool AnalyticWall(const Pose3& world_from_cam, const mmvo::PinholeCamera& camera, int x, int y,
                  double* z) {
  const Vec3 ray = world_from_cam.linear() * camera.Unproject(Vec2(x + 0.5, y + 0.5), 1.0);
  const Vec3 o = world_from_cam.translation();
  const double bounds[6] = {0, 10, -1, 1, 0, 2.7};
  double best = 1e30;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      if (std::abs(ray[axis]) < 1e-12) continue;
      const double t = (bounds[2 * axis + side] - o[axis]) / ray[axis];
      if (t > 1e-9 && t < best) best = t;
    }
  }
  const Vec3 p = o + best * ray;
  int near_edges = 0;
  for (int axis = 0; axis < 3; ++axis) {
    near_edges += std::min(std::abs(p[axis] - bounds[2 * axis]),
                           std::abs(p[axis] - bounds[2 * axis + 1])) < 0.02;
  }
  *z = best;  // the ray has unit z in the optical frame
  return near_edges <= 1;
}

TEST(OsmesaView, DepthOfCorridorWallsWithin1mm) {
  FrameSource source(testing::StraightCorridor(10.0, 2.0, 2.7, 5.0), false);
  const mmvo::PinholeCamera camera = source.rig().left;
  OsmesaView view(source.world(), {}, camera.width, camera.height);
  const FrameTruth truth = source.Truth(0);
  const RasterTruth raster = view.Render(camera, truth.world_from_cam0, {});
  double worst = 0;
  int checked = 0;
  for (int y = 0; y < camera.height; y += 3) {
    for (int x = 0; x < camera.width; x += 3) {
      double z;
      if (!AnalyticWall(truth.world_from_cam0, camera, x, y, &z)) continue;
      worst = std::max(worst, std::abs(raster.depth_m.at(x, y) - z));
      EXPECT_EQ(raster.instance.at(x, y), 0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20000);
  EXPECT_LT(worst, 0.001) << "worst depth error [m]";
}

}  // namespace
}  // namespace sim
