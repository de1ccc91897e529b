#include "mmvo/frontend/features.h"

#include <gtest/gtest.h>

#include <map>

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

TEST(Features, BadOptionsAreRejected) {
  FeatureOptions options;
  options.min_fast_threshold = 30;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(DetectFeatures(Image8(64, 64), options), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
