#include "mmvo/segmentation/sequential_ransac.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

// A background seen by a camera that moves 0.2 m and turns 2 degrees, plus two boxes with
// their own clearly different motions.
SyntheticSegmentationOptions ThreeMotions(double sigma_at_1m, double outliers) {
  SyntheticSegmentationOptions o;
  o.motions = {{400, Vec3(0, 0, 6), 3.0, Vec3(0.02, 0, -0.2), Vec3(0, 0.035, 0)},
               {120, Vec3(-1.5, 0.3, 3), 0.4, Vec3(0.3, 0, 0.1), Vec3(0, -0.1, 0)},
               {80, Vec3(1.2, 0.2, 4), 0.4, Vec3(-0.1, 0, 0.4), Vec3(0.05, 0.2, 0)}};
  o.sigma_at_1m = sigma_at_1m;
  o.outlier_share = outliers;
  return o;
}

TEST(SequentialRansac, NoiseFreeMotionsAreRecoveredExactly) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.0, 0.0));
  const Segmentation s = SequentialRansac().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
}

TEST(SequentialRansac, NoisyWithOutliers) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.002, 0.1));
  const Segmentation s = SequentialRansac().Segment(c.correspondences);
  EXPECT_EQ(s.motions.size(), 3u);
  int wrong_inliers = 0;
  for (size_t i = 0; i < c.labels.size(); ++i) {
    if (c.labels[i] >= 0 && s.labels[i] < 0) ++wrong_inliers;
  }
  EXPECT_LT(wrong_inliers, int(c.labels.size()) / 20) << "true points marked outlier";
}

TEST(SequentialRansac, PointOrderDoesNotChangeThePartitionOfNoiseFreeData) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.0, 0.0));
  std::vector<int> order(c.correspondences.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int((i * 7919) % order.size());
  ASSERT_EQ(std::set<int>(order.begin(), order.end()).size(), order.size());
  std::vector<Correspondence> shuffled;
  std::vector<int> truth;
  for (int i : order) shuffled.push_back(c.correspondences[i]), truth.push_back(c.labels[i]);
  EXPECT_TRUE(SamePartition(SequentialRansac().Segment(shuffled).labels, truth));
}

TEST(SequentialRansac, DegenerateInputGivesAClearResult) {
  const SequentialRansac ransac;
  EXPECT_TRUE(ransac.Segment({}).motions.empty());
  const std::vector<Correspondence> two{{Vec3(0, 0, 1), Vec3(0, 0, 1)},
                                        {Vec3(1, 0, 1), Vec3(1, 0, 1)}};
  const Segmentation s2 = ransac.Segment(two);
  EXPECT_TRUE(s2.motions.empty());
  EXPECT_EQ(s2.labels, (std::vector<int>{-1, -1}));
  std::vector<Correspondence> line;
  for (int i = 0; i < 30; ++i) line.push_back({Vec3(0.1 * i, 0, 2), Vec3(0.1 * i, 0, 2.2)});
  const Segmentation s3 = ransac.Segment(line);
  EXPECT_TRUE(s3.motions.empty()) << "collinear points fix no rotation";
  SyntheticSegmentationOptions one;
  one.motions = {{100, Vec3(0, 0, 3), 1.0, Vec3(0, 0, -0.1), Vec3(0, 0.02, 0)}};
  const auto c = MakeSyntheticCase(one);
  const Segmentation s1 = ransac.Segment(c.correspondences);
  EXPECT_EQ(s1.motions.size(), 1u);
}

TEST(SamePartition, RenamingIsTheSamePartitionMergingIsNot) {
  EXPECT_TRUE(SamePartition(std::vector<int>{0, 0, 1, -1}, std::vector<int>{3, 3, 0, -1}));
  EXPECT_FALSE(SamePartition(std::vector<int>{0, 0, 1, -1}, std::vector<int>{0, 0, 0, -1}));
  EXPECT_FALSE(SamePartition(std::vector<int>{0, 1}, std::vector<int>{0, 0}));
  EXPECT_FALSE(SamePartition(std::vector<int>{0, -1}, std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace mmvo
