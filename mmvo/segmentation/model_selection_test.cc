#include "mmvo/segmentation/model_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mmvo/segmentation/hypotheses.h"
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

// A wall of 15 x `wall_columns` points 5 m ahead that stays put, and a box of 75 points 3 m ahead
// (a 5 x 5 grid across the floor plane at 3 heights) turning `turn_rad` about its vertical axis,
// with noise of the stated 1 cm drawn from raw mt19937 words (Box-Muller), the box last.
std::vector<Correspondence> WallAndSpinningBox(double turn_rad, const Vec3& box_shift,
                                               int wall_columns = 20) {
  std::mt19937 words(7);
  auto gaussian = [&] {
    const double u = (double(words()) + 1) / 4294967297.0, v = double(words()) / 4294967296.0;
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v);
  };
  auto noisy = [&](const Vec3& p) -> Vec3 {  // a Vec3, not an Eigen expression of temporaries
    const double x = gaussian(), y = gaussian(), z = gaussian();
    return p + 0.01 * Vec3(x, y, z);
  };
  std::vector<Correspondence> c;
  for (int i = 0; i < 15 * wall_columns; ++i) {
    const Vec3 p(-2 + 4 * (i % wall_columns) / (wall_columns - 1.0),
                 -1 + 2 * (i / wall_columns) / 14.0, 5);
    c.push_back({p, noisy(p), 0.01});
  }
  const Vec3 centre(0.5, 0, 3);
  const Pose3 spin = Eigen::Translation3d(centre + box_shift) *
                     Eigen::AngleAxisd(turn_rad, Vec3::UnitY()) * Eigen::Translation3d(-centre);
  for (int level = 0; level < 3; ++level) {
    for (int k = 0; k < 25; ++k) {
      const Vec3 p = centre + Vec3(0.1 * (k % 5 - 2), 0.3 * (level - 1), 0.1 * (k / 5 - 2));
      c.push_back({p, noisy(spin * p), 0.01});
    }
  }
  return c;
}

TEST(SelectModels, PointsThatBothMotionsExplainGoWithTheirNeighbours) {
  // 20 degrees: the box's outer points move 5-7 sigma, the 12 at 0.1 m from its axis about
  // 3.5 sigma and the 3 on the axis not at all, so that both motions explain those alike.
  const auto c = WallAndSpinningBox(20 * M_PI / 180, Vec3::Zero());
  const std::vector<std::vector<int>> truth{Range(0, 300), Range(300, 375)};
  auto box_points_lost = [&](const Segmentation& s) {
    EXPECT_EQ(s.motions.size(), 2u);
    int lost = 0;
    for (int i = 300; i < 375; ++i) lost += s.labels[i] != s.labels[300];  // a corner
    return lost;
  };
  ModelSelectionOptions global;
  global.spatial_neighbours = 0;
  const int lost_without = box_points_lost(SelectModels(c, truth, global));
  const ModelSelectionOptions spatial;
  const int lost_with = box_points_lost(SelectModels(c, truth, spatial, NearestNeighbours(c, 8)));
  EXPECT_GE(lost_without, 3) << "the points on the axis go to the larger body";
  EXPECT_EQ(lost_with, 0) << "with the spatial prior the box keeps them";
  EXPECT_EQ(box_points_lost(SelectModels(c, truth, spatial)), lost_without)
      << "without neighbours the spatial prior is off";
}

TEST(SelectModels, AMotionOfferedBesideAClusterThatSwallowedItIsKept) {
  // The box slides 3.5 sigma beside a wall of 1200 points: the wall's gate admits most of the
  // box's points, so a cluster of all points keeps them, and the box's own cluster overlaps it.
  const auto c = WallAndSpinningBox(0, Vec3(0.035, 0, 0), 80);
  const int wall = 1200, n = int(c.size());
  const auto neighbours = NearestNeighbours(c, 8);
  const Segmentation swallowed = SelectModels(c, {Range(0, n)}, {}, neighbours);
  ASSERT_EQ(swallowed.motions.size(), 1u) << "one cluster, one motion";
  // The same cluster, and the box's points offered again (as a guided round does with the
  // motions of the round before). Counted twice, the box's points would make the two parts
  // look costlier than one motion for all, and the box would merge away.
  const Segmentation s = SelectModels(c, {Range(0, n), Range(wall, n)}, {}, neighbours);
  ASSERT_EQ(s.motions.size(), 2u);
  const Vec3 centre(0.5, 0, 3);
  EXPECT_LT((s.motions[1] * centre - (centre + Vec3(0.035, 0, 0))).norm(), 0.005)
      << "the box's centre where it went";
  int wrong = 0;
  for (int i = 0; i < n; ++i) wrong += s.labels[i] != (i < wall ? 0 : 1);
  EXPECT_LE(wrong, 3) << "of " << n << " points";
}

// A tight ground with a heavy tail, as stereo residuals have: 175 points 0.1 sigma off and 25
// (every 8th) 1.5 sigma off towards +x. Beside it, a box of 20 points that slid 2.5 sigma
// along +x, with noise of 0.6 sigma. The box explains the ground's tail points better (1
// sigma) than the ground's median scale does (0.25, floored), but the ground's tail scale
// (0.6) explains them well.
std::vector<Correspondence> HeavyTailedGroundAndBox() {
  std::vector<Correspondence> c;
  const double sigma = 0.01;
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(-2 + 4 * (i % 20) / 19.0, -1 + 2 * (i / 20) / 9.0, 4);
    const double off = i % 8 == 0 ? 1.5 * sigma : (i % 2 ? 0.1 : -0.1) * sigma;
    c.push_back({p, p + Vec3(off, 0, 0), sigma});
  }
  for (int k = 0; k < 20; ++k) {
    const Vec3 p(0.5 + 0.1 * (k % 5), -0.2 + 0.1 * (k / 5), 3);
    c.push_back({p, p + Vec3((2.5 + (k % 2 ? 0.6 : -0.6)) * sigma, 0, 0), sigma});
  }
  return c;
}

TEST(SelectModels, AGroundsTailPointsStayWithTheGround) {
  const auto c = HeavyTailedGroundAndBox();
  const Segmentation s = SelectModels(c, {Range(0, 200), Range(200, 220)}, {});
  ASSERT_EQ(s.motions.size(), 2u) << "at the median scale, the box takes the tail points, its "
                                     "refit moves towards the ground and it merges away";
  int wrong = 0;
  for (int i = 0; i < 220; ++i) wrong += s.labels[i] != (i < 200 ? 0 : 1);
  EXPECT_EQ(wrong, 0) << "at the median scale, the 25 tail points would go to the box";
  EXPECT_NEAR(s.motions[1].translation().x(), 0.025, 0.002) << "the box's refit, unpulled";
}

// Pairs of points at one place, moved by +-r sigma along x (so the fit is the identity): 55
// pairs at r = 1.54 x `unit` (the chi median: scale `unit`), 35 at 2, 10 at 2.5 (the 90 %
// quantile: tail scale `unit`), then one pair at each of `tail` (in sigmas, not scaled).
std::vector<Correspondence> PairsMovedApart(double unit, const std::vector<double>& tail) {
  const double sigma = 0.01;
  std::vector<double> offsets;
  for (const auto& [r, pairs] :
       std::vector<std::pair<double, int>>{{1.54, 55}, {2.0, 35}, {2.5, 10}}) {
    for (int k = 0; k < pairs; ++k) offsets.push_back(r * unit);
  }
  offsets.insert(offsets.end(), tail.begin(), tail.end());
  std::vector<Correspondence> c;
  for (size_t k = 0; k < offsets.size(); ++k) {
    const Vec3 p(-1 + 0.2 * double(k % 10), -1 + 0.2 * double(k / 10), 4 + 0.1 * double(k % 3));
    for (double sign : {1.0, -1.0}) {
      c.push_back({p, p + Vec3(sign * offsets[k] * sigma, 0, 0), sigma});
    }
  }
  return c;
}

TEST(SelectModels, AGaussianTailInlierIsKeptBeyondTheInlierGate) {
  // Scale 1: 4.6 sigma (r^2 = 21.2) is beyond the 99.9 % gate of 16.27 but within the
  // 99.999 % one of 25.9; 5.2 sigma (r^2 = 27) is beyond both.
  const auto c = PairsMovedApart(1, {4.6, 5.2});
  const int n = int(c.size());
  const Segmentation s = SelectModels(c, {Range(0, n)}, {});
  ASSERT_EQ(s.motions.size(), 1u);
  EXPECT_LT(s.motions[0].translation().norm(), 1e-9);
  EXPECT_EQ(std::count(s.labels.begin(), s.labels.end(), 0), n - 2)
      << "all but the pair at 5.2 sigma";
  EXPECT_EQ(s.labels[n - 4], 0) << "4.6 sigma: a tail inlier";
  EXPECT_EQ(s.labels[n - 1], Segmentation::kOutlier) << "5.2 sigma";
}

TEST(SelectModels, TheGateIsNeverTighterThanTheStatedSigmasAllow) {
  // Scale 0.5: 25.9 x 0.5^2 = 6.5 would drop the pair at 3.5 sigma (r^2 = 12.25), but the
  // floor of 16.27 at the stated sigmas keeps it; 4.2 sigma (17.6) is beyond the floor.
  const auto c = PairsMovedApart(0.5, {3.5, 4.2});
  const int n = int(c.size());
  const Segmentation s = SelectModels(c, {Range(0, n)}, {});
  ASSERT_EQ(s.motions.size(), 1u);
  EXPECT_EQ(s.labels[n - 4], 0) << "3.5 sigma: within the floor";
  EXPECT_EQ(s.labels[n - 1], Segmentation::kOutlier) << "4.2 sigma";
}

TEST(SelectModels, NeighbourListsAreChecked) {
  const auto c = WallAndSpinningBox(0, Vec3::Zero());
  auto neighbours = NearestNeighbours(c, 8);
  neighbours.pop_back();
  EXPECT_THROW(SelectModels(c, {Range(0, 375)}, {}, neighbours), std::invalid_argument);
  neighbours = NearestNeighbours(c, 8);
  neighbours[5][0] = 375;
  EXPECT_THROW(SelectModels(c, {Range(0, 375)}, {}, neighbours), std::invalid_argument);
  neighbours[5][0] = 5;  // itself
  EXPECT_THROW(SelectModels(c, {Range(0, 375)}, {}, neighbours), std::invalid_argument);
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
