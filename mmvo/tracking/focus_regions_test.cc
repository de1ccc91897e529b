#include "mmvo/tracking/focus_regions.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

StereoFrame FrameWith(int index, const std::vector<Vec2>& pixels) {
  StereoFrame frame;
  frame.index = index;
  for (const Vec2& p : pixels) frame.features.push_back({p});
  return frame;
}

TEST(FocusRegions, ASmallLabelsBoxGrowsByTheMargin) {
  FocusOptions options;
  options.enabled = 1;
  options.margin_px = 10;
  FocusRegions focus(options);
  const StereoFrame frame = FrameWith(3, {{100, 50}, {130, 90}, {300, 200}});
  focus.Update(frame, {2, 2, 0}, {2}, 672, 376);
  const std::vector<PixelRect> regions = focus.Regions();
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0], (PixelRect{90, 40, 140, 100}));
}

TEST(FocusRegions, AnUnseenLabelsBoxWidensThenIsDropped) {
  FocusOptions options;
  options.enabled = 1;
  options.margin_px = 10;
  options.margin_per_frame_px = 5;
  options.hold_frames = 2;
  FocusRegions focus(options);
  focus.Update(FrameWith(0, {{100, 100}, {110, 110}}), {1, 1}, {1}, 672, 376);
  focus.Update(FrameWith(1, {{400, 100}}), {0}, {1}, 672, 376);
  ASSERT_EQ(focus.Regions().size(), 1u);
  EXPECT_EQ(focus.Regions()[0], (PixelRect{85, 85, 125, 125})) << "one frame unseen: +5 px";
  focus.Update(FrameWith(2, {{400, 100}}), {0}, {1}, 672, 376);
  EXPECT_EQ(focus.Regions().size(), 1u);
  focus.Update(FrameWith(3, {{400, 100}}), {0}, {1}, 672, 376);
  EXPECT_TRUE(focus.Regions().empty()) << "unseen for more than hold_frames";
}

TEST(FocusRegions, LargeRetiredAndStaticLabelsGetNone) {
  FocusOptions options;
  options.enabled = 1;
  options.max_features = 2;
  FocusRegions focus(options);
  // Label 1 has three features (large), label 3 is not live, 0 is static.
  focus.Update(FrameWith(0, {{10, 10}, {20, 20}, {30, 30}, {50, 50}, {60, 60}}), {1, 1, 1, 3, 0},
               {1}, 672, 376);
  EXPECT_TRUE(focus.Regions().empty());
  // Clipped to the image.
  focus.Update(FrameWith(1, {{5, 5}, {670, 370}}), {1, 1}, {1}, 672, 376);
  options.max_area_px2 = 1e9;
  ASSERT_EQ(focus.Regions().size(), 0u) << "larger than max_area_px2";
  FocusRegions wide(options);
  wide.Update(FrameWith(1, {{5, 5}, {670, 370}}), {1, 1}, {1}, 672, 376);
  ASSERT_EQ(wide.Regions().size(), 1u);
  EXPECT_EQ(wide.Regions()[0], (PixelRect{0, 0, 672, 376}));
  options.enabled = 0;
  FocusRegions off(options);
  off.Update(FrameWith(1, {{100, 100}}), {1}, {1}, 672, 376);
  EXPECT_TRUE(off.Regions().empty());
}

TEST(FocusRegions, BadOptionsAreRejected) {
  FocusOptions options;
  options.enabled = 1;
  options.margin_px = -1;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(FocusRegions{options}, std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
