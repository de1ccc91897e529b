// The OSMesa rasteriser against analytic answers (walls of a straight corridor, a box's id),
// and against the Embree ray caster on the same hand-built view.
#include "sim/raster/osmesa_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/dataset/cross_check.h"
#include "sim/dataset/frame_source.h"
#include "sim/dataset/overview.h"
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

TEST(OsmesaView, AgreesWithEmbreeOnABoxInTheCorridor) {
  Scenario s = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  testing::AddStaticBox(s, 7, Vec2(7.0, 0.3), Vec3(0.6, 0.5, 0.9), 0.4);
  FrameSource source(s, true);
  const mmvo::PinholeCamera camera = source.rig().left;
  OsmesaView view(source.world(), {7}, camera.width, camera.height);
  const FrameTruth truth = source.Truth(0);
  const RasterTruth raster = view.Render(camera, truth.world_from_cam0, truth.world_from_objects);
  const ViewAgreement a = CompareViews(source.Render(0), raster);
  int box = 0;
  for (uint16_t id : raster.instance.pixels) box += id == 7;
  ASSERT_GT(box, 2000) << "the box must be in view";
  EXPECT_GE(a.AgreeingShare(), 0.995)
      << a.agreeing_pixels << " of " << a.surface_pixels << " pixels agree";
  EXPECT_LT(a.median_depth_difference_mm, 1.0) << "median depth difference [mm]";
  std::printf(
      "corridor with a box: %.3f %% of %d surface pixels agree, median depth difference "
      "%.3f mm\n",
      100 * a.AgreeingShare(), a.surface_pixels, a.median_depth_difference_mm);
}

TEST(CompareViews, AHalfPixelShiftOfThePrincipalPointIsCaught) {
  Scenario s = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  testing::AddStaticBox(s, 7, Vec2(7.0, 0.3), Vec3(0.6, 0.5, 0.9), 0.4);
  FrameSource source(s, true);
  mmvo::PinholeCamera camera = source.rig().left;
  camera.cy += 0.5;  // a convention slip: pixel corners taken for centres
  OsmesaView view(source.world(), {7}, camera.width, camera.height);
  const FrameTruth truth = source.Truth(0);
  const ViewAgreement a = CompareViews(
      source.Render(0), view.Render(camera, truth.world_from_cam0, truth.world_from_objects));
  // The paper test's strict bound: at most 0.01 % of the pixels disagree.
  EXPECT_GT(a.surface_pixels - a.agreeing_pixels, 0.0001 * a.surface_pixels)
      << "the cross-check must see half a pixel";
  std::printf("principal point 0.5 px off: %d pixels disagree, median depth difference %.2f mm\n",
              a.surface_pixels - a.agreeing_pixels, a.median_depth_difference_mm);
}

TEST(Overview, FloorBoxRobotAndMarginWhereThePlanPutsThem) {
  Scenario s = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  testing::AddStaticBox(s, 7, Vec2(7.5, 0.4), Vec3(0.6, 0.5, 0.9), 0.0);
  s.duration_s = 0.2;
  const mmvo::ImageRgb image = RenderOverview(s);  // 40 px/m, 1 m margin
  ASSERT_EQ(image.width, 480);                     // (10 + 2) m
  ASSERT_EQ(image.height, 160);                    // (2 + 2) m
  auto at = [&](double x, double y) {              // world point to pixel, +y up
    return image.pixels[size_t(int((2.0 - y) * 40)) * image.width + size_t(int((x + 1) * 40))];
  };
  EXPECT_EQ(at(2.0, -0.5), (mmvo::Rgb8{0xE6, 0xE6, 0xE6})) << "floor";
  EXPECT_EQ(at(2.0, 1.6), (mmvo::Rgb8{0xFF, 0xFF, 0xFF})) << "outside the walls";
  EXPECT_EQ(at(7.5, 0.4), (mmvo::Rgb8{0xE1, 0x57, 0x59})) << "the first mover's colour";
  EXPECT_EQ(at(5.05, 0.0), (mmvo::Rgb8{0x20, 0xA0, 0x40})) << "the robot at the start";
  EXPECT_EQ(at(2.0, 1.0 + 0.01), (mmvo::Rgb8{0x30, 0x30, 0x30})) << "the wall line";
}

}  // namespace
}  // namespace sim
