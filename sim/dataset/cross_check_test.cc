// The Embree ray caster against the OSMesa rasteriser on a hand-built view: agreement on a
// box in a corridor, and a half-pixel slip of the principal point caught.
#include "sim/dataset/cross_check.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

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

}  // namespace
}  // namespace sim
