#include "mmvo/segmentation/model_selection.h"

#include <gtest/gtest.h>

#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

std::vector<int> Range(int first, int end) {
  std::vector<int> r;
  for (int i = first; i < end; ++i) r.push_back(i);
  return r;
}

TEST(NoiseScale, IsTheMedianResidualOverTheChi3MedianAtLeastTheFloor) {
  std::vector<Correspondence> c;
  for (int i = 0; i < 5; ++i) c.push_back({Vec3(i, 0, 3), Vec3(i, 0, 3 + 0.01 * (i + 1)), 0.001});
  // Residuals 10, 20, 30, 40, 50 sigma: median 30.
  EXPECT_NEAR(NoiseScale(c, Range(0, 5), Pose3::Identity(), 0.25), 30 / 1.5382, 1e-9);
  // Shifted by 0.03 m: residuals 20, 10, 0, 10, 20 sigma, median 10.
  EXPECT_NEAR(NoiseScale(c, Range(0, 5), Pose3(Eigen::Translation3d(0, 0, 0.03)), 0.25),
              10 / 1.5382, 1e-9);
  for (auto& p : c) p.to = p.from;
  EXPECT_DOUBLE_EQ(NoiseScale(c, Range(0, 5), Pose3::Identity(), 0.25), 0.25)
      << "a median residual of 0 is floored";
}

SyntheticSegmentationCase TwoBodies() {
  SyntheticSegmentationOptions o;
  o.motions = {{150, Vec3(0, 0, 5), 1.5, Vec3(0.02, 0, -0.2), Vec3(0, 0.05, 0)},
               {60, Vec3(2.5, 0, 3), 0.4, Vec3(0.3, 0, 0.1), Vec3(0, -0.2, 0.1)}};
  o.sigma_at_1m = 0.002;
  o.outlier_share = 0.05;
  return MakeSyntheticCase(o);
}

TEST(SelectModels, MergesPiecesOfOneMotionDropsTinyClustersAndReassigns) {
  const auto c = TwoBodies();
  // The background cut in two halves, the object whole, and 4 outliers as their own cluster.
  const int outliers_begin = 210, n = int(c.correspondences.size());
  const std::vector<std::vector<int>> clusters{Range(0, 75), Range(75, 150), Range(150, 210),
                                               Range(outliers_begin, outliers_begin + 4)};
  const Segmentation s = SelectModels(c.correspondences, clusters, {});
  ASSERT_EQ(s.motions.size(), 2u);
  // The larger motion comes first, and it is (nearly) the fit to the true background points:
  // the noise allows no better.
  Pose3 oracle;
  ASSERT_TRUE(FitRigidMotion(c.correspondences, Range(0, 150), &oracle));
  const Pose3 error = oracle.inverse() * s.motions[0];
  EXPECT_LT(error.translation().norm(), 0.003);
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), 0.0005);
  int wrong = 0;
  for (int i = 0; i < n; ++i) wrong += s.labels[i] != c.labels[i];
  EXPECT_LE(wrong, 3) << "of " << n << " points";
}

TEST(SelectModels, AClusterOfOutliersIsNoMotion) {
  const auto c = TwoBodies();
  const int n = int(c.correspondences.size());
  const std::vector<std::vector<int>> clusters{Range(0, 150), Range(150, 210), Range(210, n)};
  ASSERT_GE(n - 210, 8);
  const Segmentation s = SelectModels(c.correspondences, clusters, {});
  EXPECT_EQ(s.motions.size(), 2u) << "the outliers' fit needs a far wider noise scale";
}

TEST(SelectModels, NoClustersOrTooSmallOnesGiveAllOutliers) {
  const auto c = TwoBodies();
  EXPECT_TRUE(SelectModels(c.correspondences, {}, {}).motions.empty());
  const Segmentation s = SelectModels(c.correspondences, {Range(0, 4)}, {});
  EXPECT_TRUE(s.motions.empty());
  EXPECT_EQ(std::count(s.labels.begin(), s.labels.end(), Segmentation::kOutlier),
            long(c.correspondences.size()));
}

}  // namespace
}  // namespace mmvo
