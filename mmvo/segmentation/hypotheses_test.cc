#include "mmvo/segmentation/hypotheses.h"

#include <gtest/gtest.h>

#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

SyntheticSegmentationCase TwoMotions(double sigma_at_1m) {
  SyntheticSegmentationOptions o;
  o.motions = {{60, Vec3(0, 0, 5), 1.5, Vec3(0.02, 0, -0.2), Vec3(0, 0.05, 0)},
               {60, Vec3(4, 0, 5), 0.4, Vec3(0.3, 0, 0.1), Vec3(0, -0.2, 0.1)}};
  o.sigma_at_1m = sigma_at_1m;
  return MakeSyntheticCase(o);
}

TEST(TriadMotion, ExactOnNoiseFreeTriangles) {
  const auto c = TwoMotions(0);
  const auto motion = TriadMotion(c.correspondences[0], c.correspondences[5], c.correspondences[9]);
  ASSERT_TRUE(motion);
  EXPECT_TRUE(motion->isApprox(c.motions[0], 1e-9));
}

TEST(TriadMotion, CollinearOrCoincidentPointsHaveNone) {
  const Correspondence a{Vec3(0, 0, 1), Vec3(0, 0, 2)}, b{Vec3(1, 0, 1), Vec3(1, 0, 2)},
      c{Vec3(2, 0, 1), Vec3(2, 0, 2)};
  EXPECT_FALSE(TriadMotion(a, b, c));
  EXPECT_FALSE(TriadMotion(a, a, b));
}

TEST(HypothesisSampler, DrawsFromOneBodyAndRejectsMixedTriplets) {
  const auto c = TwoMotions(0);
  const HypothesisSampler sampler(c.correspondences, {});
  std::mt19937 generator(3);
  std::vector<int> everyone(c.correspondences.size());
  for (size_t i = 0; i < everyone.size(); ++i) everyone[i] = int(i);
  // Seeded on the second body, its neighbours are its own points: the exact motion.
  const auto own = sampler.Sample(70, everyone, generator);
  ASSERT_TRUE(own);
  EXPECT_TRUE(own->isApprox(c.motions[1], 1e-9));
  // A pool of the seed plus points of the other body only: every triplet breaks distances.
  std::vector<int> mixed{70};
  for (int i = 0; i < 60; ++i) mixed.push_back(i);
  EXPECT_FALSE(sampler.Sample(70, mixed, generator));
}

TEST(SpreadSeeds, EveryPointSeedsAboutEqually) {
  std::vector<int> pool{4, 8, 15, 16, 23, 42};
  std::mt19937 generator(1);
  const std::vector<int> seeds = SpreadSeeds(pool, 14, generator);
  ASSERT_EQ(seeds.size(), 14u);
  for (int p : pool) {
    const auto n = std::count(seeds.begin(), seeds.end(), p);
    EXPECT_TRUE(n == 2 || n == 3) << p << " seeded " << n << " times";
  }
  EXPECT_TRUE(SpreadSeeds({}, 5, generator).empty());
}

TEST(NormalisedResiduals, MatchesTheDoublePrecisionResidual) {
  auto c = TwoMotions(0.003);
  // Along-ray sigmas up to 200 times the cross-ray one: the float form must not cancel.
  for (size_t i = 0; i < c.correspondences.size(); ++i) {
    c.correspondences[i].sigma = 0.001;
    c.correspondences[i].sigma_ray = 0.001 * (1 + i % 200);
  }
  const std::vector<Pose3> hypotheses{c.motions[0], c.motions[1], Pose3::Identity()};
  const ResidualMatrix r = NormalisedResiduals(c.correspondences, hypotheses);
  ASSERT_EQ(r.rows(), long(c.correspondences.size()));
  ASSERT_EQ(r.cols(), 3);
  for (size_t i = 0; i < c.correspondences.size(); ++i) {
    for (int h = 0; h < 3; ++h) {
      const double expected = NormalisedResidual2(c.correspondences[i], hypotheses[h]);
      EXPECT_NEAR(r(i, h), expected, 1e-3 * std::max(1.0, expected)) << i << " " << h;
    }
  }
}

TEST(NearestNeighbours, AreTheClosestOtherPointsNearestFirst) {
  std::vector<Correspondence> c;
  for (double x : {0.0, 1.0, 3.0, 7.0}) c.push_back({Vec3(x, 0, 2), Vec3(x, 0, 2), 0.01});
  const auto two = NearestNeighbours(c, 2);
  ASSERT_EQ(two.size(), 4u);
  EXPECT_EQ(two[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(two[2], (std::vector<int>{1, 0}));
  EXPECT_EQ(two[3], (std::vector<int>{2, 1}));
  EXPECT_EQ(NearestNeighbours(c, 10)[1], (std::vector<int>{0, 2, 3})) << "at most the others";
  EXPECT_TRUE(NearestNeighbours(c, 0)[0].empty());
  EXPECT_TRUE(NearestNeighbours({}, 3).empty());
}

}  // namespace
}  // namespace mmvo
