#include "mmvo/segmentation/t_linkage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "mmvo/segmentation/linkage.h"
#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

TEST(SoftPreferences, VotesDecayWithTheResidualAndEndAtFiveTau) {
  const double tau = 1.2;
  ResidualMatrix r2(1, 4);
  r2 << 0, float(tau * tau), float(25 * tau * tau), float(25.2 * tau * tau);
  const SoftPreferences p(r2, tau);
  EXPECT_FLOAT_EQ(p.Vote(0, 0), 1);
  EXPECT_NEAR(p.Vote(0, 1), std::exp(-1.0), 1e-6);
  EXPECT_NEAR(p.Vote(0, 2), std::exp(-5.0), 1e-6);
  EXPECT_EQ(p.Vote(0, 3), 0) << "beyond 5 tau";
}

TEST(SoftPreferences, TanimotoDistanceAndMinimumMerge) {
  // Votes (1, 0), (1, 1), (0, 1) and (1, e^-1).
  ResidualMatrix r2(4, 2);
  r2 << 0, kFar, 0, 0, kFar, 0, 0, 1;
  SoftPreferences p(r2, 1);
  EXPECT_FLOAT_EQ(p.Distance(0, 1), 0.5f) << "1 - 1 / (1 + 2 - 1)";
  EXPECT_FLOAT_EQ(p.Distance(1, 0), 0.5f);
  EXPECT_FLOAT_EQ(p.Distance(0, 2), 1) << "no vote shared";
  EXPECT_FLOAT_EQ(p.Distance(1, 1), 0);
  const float e = std::exp(-1.f);
  EXPECT_NEAR(p.Distance(1, 3), 1 - (1 + e) / (2 + 1 + e * e - 1 - e), 1e-6);
  p.IntersectInto(1, 3);  // (1, 1) and (1, e^-1): (1, e^-1)
  EXPECT_FLOAT_EQ(p.Vote(1, 0), 1);
  EXPECT_NEAR(p.Vote(1, 1), e, 1e-7);
  EXPECT_NEAR(p.Distance(1, 0), 1 - 1 / (1 + e * e), 1e-6) << "the norm follows the merge";
}

// Agglomerate with its cached nearest neighbours against the plain loop: merge the closest
// pair of all, until every pair is 1 apart. 60 points in 3 groups voting mostly for their
// group's hypotheses, with random residuals (no ties).
TEST(SoftPreferences, AgglomerateMatchesTheClosestPairLoop) {
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 generator(seed);
    std::uniform_real_distribution<float> near(0, 25), coin(0, 1);
    ResidualMatrix r2(60, 45);
    for (int i = 0; i < 60; ++i) {
      for (int h = 0; h < 45; ++h)
        r2(i, h) = i % 3 == h % 3 || coin(generator) < 0.1f ? near(generator) : kFar;
    }
    SoftPreferences cached(r2, 1), plain(r2, 1);
    std::vector<std::vector<int>> expected(60);
    for (int i = 0; i < 60; ++i) expected[i] = {i};
    while (true) {
      float best = 1;
      int best_a = -1, best_b = -1;
      for (int a = 0; a < 60; ++a) {
        for (int b = a + 1; b < 60; ++b) {
          if (expected[a].empty() || expected[b].empty()) continue;
          if (const float d = plain.Distance(a, b); d < best) best = d, best_a = a, best_b = b;
        }
      }
      if (best_a < 0) break;
      plain.IntersectInto(best_a, best_b);
      expected[best_a].insert(expected[best_a].end(), expected[best_b].begin(),
                              expected[best_b].end());
      expected[best_b].clear();
    }
    std::erase_if(expected, [](const auto& cluster) { return cluster.empty(); });
    for (auto& cluster : expected) std::sort(cluster.begin(), cluster.end());
    auto found = Agglomerate(cached, 60);
    std::sort(found.begin(), found.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(found, expected) << "seed " << seed;
    EXPECT_GT(found.size(), 1u) << "seed " << seed;
  }
}

TEST(TLinkage, NoiseFreeMotionsAreRecoveredExactly) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.0, 0.0, 0.0));
  const Segmentation s = TLinkage().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
}

TEST(TLinkage, OptionsAreChecked) {
  TLinkageOptions o;
  o.tau = 0;
  EXPECT_THROW(TLinkage{o}, std::invalid_argument);
  o = {};
  o.min_points = 2;
  EXPECT_THROW(TLinkage{o}, std::invalid_argument);
  o = {};
  o.sampling.neighbours = 0;
  EXPECT_THROW(TLinkage{o}, std::invalid_argument);
  o = {};
  o.hypotheses = TLinkageOptions::kMaxHypotheses + 1;
  EXPECT_THROW(TLinkage{o}, std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
