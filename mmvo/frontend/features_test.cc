#include "mmvo/frontend/features.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "mmvo/frontend/synthetic_image.h"

namespace mmvo {
namespace {

TEST(Features, BucketingCapsEveryCellAndKeepsTheBorder) {
  Image8 left, right;
  testing::StereoPair(672, 376, 10, 1.0, left, right);
  FeatureOptions options;
  const DetectionResult r = DetectFeatures(left, options);
  ASSERT_GT(r.features.size(), 300u);
  std::map<std::pair<int, int>, int> per_cell;
  for (const Feature& f : r.features) {
    EXPECT_GE(f.u, options.border_px);
    EXPECT_LT(f.u, 672 - options.border_px + 1);
    ++per_cell[{int(f.u) / options.cell_px, int(f.v) / options.cell_px}];
  }
  for (const auto& [cell, count] : per_cell) EXPECT_LE(count, options.max_per_cell);
  EXPECT_GT(per_cell.size(), 150u) << "features spread over the image";
  EXPECT_EQ(r.threshold_used, options.fast_threshold);
}

TEST(Features, LowContrastLowersTheThreshold) {
  Image8 left, right;
  testing::StereoPair(672, 376, 10, 0.08, left, right);
  const DetectionResult r = DetectFeatures(left);
  EXPECT_LT(r.threshold_used, 20);
  EXPECT_GE(r.threshold_used, 7);
}

TEST(Features, AFocusRegionAddsCornersOnTopOfTheFramesOwn) {
  Image8 left, right;
  testing::StereoPair(672, 376, 10, 1.0, left, right);
  FeatureOptions options;
  const DetectionResult plain = DetectFeatures(left, options);
  const PixelRect region{200, 100, 264, 164};
  const DetectionResult focused = DetectFeatures(left, options, {region, region});
  ASSERT_GT(focused.focus_features, 0);
  ASSERT_EQ(focused.features.size(), plain.features.size() + size_t(focused.focus_features));
  // The frame's own come first, unchanged.
  for (size_t i = 0; i < plain.features.size(); ++i) {
    EXPECT_EQ(focused.features[i].u, plain.features[i].u);
    EXPECT_EQ(focused.features[i].v, plain.features[i].v);
  }
  std::map<std::pair<int, int>, int> per_focus_cell;
  std::set<std::pair<int, int>> pixels;
  for (const Feature& f : focused.features) {
    EXPECT_TRUE(pixels.insert({int(f.u), int(f.v)}).second) << "no corner twice";
  }
  for (size_t i = plain.features.size(); i < focused.features.size(); ++i) {
    const Feature& f = focused.features[i];
    EXPECT_GE(f.u, region.x0);
    EXPECT_LT(f.u, region.x1 + 1);
    EXPECT_GE(f.v, region.y0);
    EXPECT_LT(f.v, region.y1 + 1);
  }
  for (const Feature& f : focused.features) {
    if (f.u < region.x0 || f.u >= region.x1 || f.v < region.y0 || f.v >= region.y1) continue;
    ++per_focus_cell[{int(f.u) / options.focus_cell_px, int(f.v) / options.focus_cell_px}];
  }
  // A cell may hold more of the frame's own corners than the cap, but no focus corner then.
  int inside_plain = 0;
  for (const Feature& f : plain.features) {
    inside_plain += f.u >= region.x0 && f.u < region.x1 && f.v >= region.y0 && f.v < region.y1;
  }
  int inside_focused = 0;
  for (const auto& [cell, count] : per_focus_cell) inside_focused += count;
  EXPECT_GT(inside_focused, inside_plain);
  EXPECT_LE(inside_focused,
            std::max(inside_plain, 0) + 64 * 64 / (options.focus_cell_px * options.focus_cell_px) *
                                            options.focus_max_per_cell);
}

TEST(Features, BadOptionsAreRejected) {
  FeatureOptions options;
  options.min_fast_threshold = 30;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(DetectFeatures(Image8(64, 64), options), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
