#include "mmvo/frontend/descriptor.h"

#include <gtest/gtest.h>

#include "mmvo/frontend/synthetic_image.h"

namespace mmvo {
namespace {

// The lattice texture moved by a whole number of pixels: right(x, y) = left(x + 5, y).
TEST(Brief, ShiftedImageGivesIdenticalDescriptorsAndStrangersDiffer) {
  Image8 image, shifted;
  testing::StereoPair(320, 240, 5.0, 1.0, image, shifted);
  std::vector<Feature> in_image, in_shifted;
  for (int y = 20; y < 220; y += 17) {
    for (int x = 30; x < 290; x += 23) {
      in_image.push_back({x + 0.5, y + 0.5, 0});
      in_shifted.push_back({x - 5 + 0.5, y + 0.5, 0});
    }
  }
  const BriefExtractor brief;
  const auto a = brief.Compute(image, in_image);
  const auto b = brief.Compute(shifted, in_shifted);
  double stranger_mean = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(HammingDistance(a[i], b[i]), 0) << "feature " << i;
    stranger_mean += HammingDistance(a[i], b[(i + 7) % b.size()]) / double(a.size());
  }
  EXPECT_GT(stranger_mean, 90) << "unrelated patches should differ in about half the bits";
}

TEST(Brief, SameSeedSamePatternAcrossInstances) {
  Image8 image, unused;
  testing::StereoPair(64, 64, 0.0, 1.0, image, unused);
  const std::vector<Feature> one{{32.5, 32.5, 0}};
  EXPECT_EQ(BriefExtractor().Compute(image, one), BriefExtractor().Compute(image, one));
}

TEST(Brief, FeatureAtTheBorderIsRejected) {
  Image8 image(64, 64);
  EXPECT_THROW(BriefExtractor().Compute(image, {{3.5, 30.5, 0}}), std::invalid_argument);
}

TEST(Brief, HammingDistanceCountsBits) {
  const Descriptor zero{0, 0, 0, 0}, some{0xFF, 0, 1, uint64_t(1) << 63};
  EXPECT_EQ(HammingDistance(zero, some), 10);
}

}  // namespace
}  // namespace mmvo
