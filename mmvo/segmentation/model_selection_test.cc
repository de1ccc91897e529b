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

// 15 points of one body moved exactly by `motion`, then 3 points that moved 0.2 m otherwise.
std::vector<Correspondence> BodyWithThreeOutliers(const Pose3& motion) {
  std::vector<Correspondence> c;
  for (int i = 0; i < 18; ++i) {
    const Vec3 p(0.1 * (i % 4), 0.13 * (i % 3), 4 + 0.07 * (i % 5));
    c.push_back({p, motion * p, 0.005});
    if (i >= 15) c.back().to += Vec3(0.2, -0.1, 0.1);
  }
  return c;
}

Pose3 SmallMotion() {
  return Pose3(Eigen::Translation3d(0.05, 0, -0.1) *
               Eigen::AngleAxisd(0.05, Vec3(0, 1, 0).normalized()));
}

TEST(LeastMedianStart, AnExactTripletBeatsALeastSquaresFitPulledByOutliers) {
  const Pose3 truth = SmallMotion();
  const auto c = BodyWithThreeOutliers(truth);
  Pose3 pulled;
  ASSERT_TRUE(FitRigidMotion(c, Range(0, 18), &pulled));
  ASSERT_GT((pulled.translation() - truth.translation()).norm(), 0.01) << "the outliers pull it";
  const Pose3 start = LeastMedianStart(c, Range(0, 18), pulled, 16, 2);
  EXPECT_LT((start.translation() - truth.translation()).norm(), 1e-9);
  EXPECT_LT((start.linear() - truth.linear()).norm(), 1e-9);
  const Pose3 kept = LeastMedianStart(c, Range(0, 18), pulled, 0, 2);
  EXPECT_TRUE(kept.isApprox(pulled)) << "no triplets: the fit is kept";
}

TEST(LeastMedianStart, ACleanClusterKeepsItsLeastSquaresFit) {
  auto c = BodyWithThreeOutliers(SmallMotion());
  c.resize(15);
  // Noise of +-1 sigma: every triplet fit is worse than the fit to all 15.
  for (size_t i = 0; i < c.size(); ++i) c[i].to.x() += (i % 2 ? 0.005 : -0.005);
  Pose3 fit;
  ASSERT_TRUE(FitRigidMotion(c, Range(0, 15), &fit));
  EXPECT_TRUE(LeastMedianStart(c, Range(0, 15), fit, 16, 2).isApprox(fit));
}

TEST(FitRobustly, TrimsAnOutlierWithALongLeverFromASmallCluster) {
  // A box side seen obliquely (15 points on the plane x = -1.7 m, depth noise of half a
  // sigma) and one point of another body 2 m away: a least-squares start tilts to reach it,
  // its median scale grows past 2 and its gate keeps everything.
  const Pose3 truth(Eigen::Translation3d(0, 0, -0.16) * Eigen::AngleAxisd(0.01, Vec3(0, 1, 0)));
  std::vector<Correspondence> c;
  for (int i = 0; i < 15; ++i) {
    const Vec3 p(-1.7, -0.5 + 0.07 * i, 2.1 + 0.1 * (i % 5));
    c.push_back({p, truth * p, 0.0045, 0.045});
    c.back().to += (i % 2 ? 0.0225 : -0.0225) * c.back().to.normalized();
  }
  const Vec3 far_point(0.18, 0.45, 1.12);
  c.push_back({far_point, truth * far_point + Vec3(0.2, 0, 0.2), 0.0025, 0.013});
  ModelSelectionOptions least_squares_start;
  least_squares_start.start_triplets = 0;
  const auto pulled = FitRobustly(c, Range(0, 16), least_squares_start);
  ASSERT_TRUE(pulled);
  ASSERT_EQ(pulled->members.size(), 16u) << "the case must defeat a least-squares start";
  const auto fitted = FitRobustly(c, Range(0, 16), {});
  ASSERT_TRUE(fitted);
  EXPECT_EQ(fitted->members, Range(0, 15));
  EXPECT_LT(fitted->scale, 0.5);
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
