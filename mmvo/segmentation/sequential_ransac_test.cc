#include "mmvo/segmentation/sequential_ransac.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

TEST(SequentialRansac, NoiseFreeMotionsAreRecoveredExactly) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.0, -1, 0.0));
  const Segmentation s = SequentialRansac().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
}

TEST(SequentialRansac, NoisyWithOutliers) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.002, -1, 0.1));
  const Segmentation s = SequentialRansac().Segment(c.correspondences);
  EXPECT_EQ(s.motions.size(), 3u);
  int wrong_inliers = 0;
  for (size_t i = 0; i < c.labels.size(); ++i) {
    if (c.labels[i] >= 0 && s.labels[i] < 0) ++wrong_inliers;
  }
  EXPECT_LT(wrong_inliers, int(c.labels.size()) / 20) << "true points marked outlier";
}

TEST(SequentialRansac, PointOrderDoesNotChangeThePartitionOfNoiseFreeData) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.0, -1, 0.0));
  std::vector<int> order(c.correspondences.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int((i * 7919) % order.size());
  ASSERT_EQ(std::set<int>(order.begin(), order.end()).size(), order.size());
  std::vector<Correspondence> shuffled;
  std::vector<int> truth;
  for (int i : order) shuffled.push_back(c.correspondences[i]), truth.push_back(c.labels[i]);
  EXPECT_TRUE(SamePartition(SequentialRansac().Segment(shuffled).labels, truth));
}

}  // namespace
}  // namespace mmvo
