// The streamed frames of mmvo check: the renderer's images as the dataset writer would write
// them, in any order asked for, a mask per frame given and none beyond the frames asked for.
#include "tools/check/rendered_images.h"

#include <gtest/gtest.h>

#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"
#include "sim/testing/test_scenarios.h"

namespace mmvo_check {
namespace {

namespace fs = std::filesystem;

sim::Scenario SmallScenario() {
  sim::Scenario scenario = sim::testing::StraightCorridor();
  scenario.camera.width = 96;
  scenario.camera.height = 64;
  scenario.camera.fx = scenario.camera.fy = 60;
  scenario.camera.cx = 48;
  scenario.camera.cy = 32;
  sim::testing::AddStaticBox(scenario, 1, {7, 0.2}, {0.5, 0.5, 0.8}, 0.3);
  return scenario;
}

TEST(RenderedImages, GivesTheRenderersFramesAndWritesTheirMasks) {
  const sim::Scenario scenario = SmallScenario();
  const fs::path dataset = fs::temp_directory_path() / "mmvo_rendered_images";
  fs::remove_all(dataset);
  sim::FrameSource reference(scenario, /*render=*/true);
  RenderedImages images(scenario, dataset, /*frames=*/3, /*threads=*/2);
  EXPECT_EQ(images.size().width, 96);
  EXPECT_EQ(images.size().height, 64);
  mmvo::Image8 left, right;
  for (int frame : {0, 1, 0, 2}) {  // in order, then back: rendered again
    images.Load(frame, &left, &right);
    const sim::StereoFrame expected = reference.Render(frame);
    EXPECT_EQ(left.pixels, expected.left.pixels) << "frame " << frame;
    EXPECT_EQ(right.pixels, expected.right.pixels) << "frame " << frame;
    const fs::path mask = dataset / "gt" / "instance_0" / mmvo::FrameFileName(frame, ".png");
    ASSERT_TRUE(fs::exists(mask)) << mask;
    EXPECT_EQ(mmvo::ReadPng16(mask).pixels, expected.instance.pixels) << mask;
  }
  EXPECT_FALSE(fs::exists(dataset / "gt" / "instance_0" / mmvo::FrameFileName(3, ".png")))
      << "no frame beyond the 3 asked for";
  EXPECT_THROW(images.Load(3, &left, &right), std::out_of_range);
  EXPECT_EQ(images.frames_rendered(), 4);
}

}  // namespace
}  // namespace mmvo_check
