#include "mmvo/segmentation/preference_clustering.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

TEST(PreferenceSimilarity, IsOneForIdenticalZeroForDisjointAndWeighsTopRanks) {
  const std::vector<int> a{0, 1, 2, 3}, b{4, 5, 6, 7}, top_shared{0, 9, 8, 7},
      bottom_shared{9, 8, 7, 3};
  EXPECT_DOUBLE_EQ(PreferenceSimilarity(a, a, 4), 1.0);
  EXPECT_DOUBLE_EQ(PreferenceSimilarity(a, b, 4), 0.0);
  // Weights 1, 3/4, 1/2, 1/4 (sum of squares 30/16): sharing the first hypothesis at rank 0 in
  // both gives 1 / (30/16); sharing the last (rank 3 and 3) gives (1/16) / (30/16).
  EXPECT_NEAR(PreferenceSimilarity(a, top_shared, 4), 16.0 / 30.0, 1e-12);
  EXPECT_NEAR(PreferenceSimilarity(a, bottom_shared, 4), 1.0 / 30.0, 1e-12);
}

TEST(TopRankedHypotheses, SortsByResidualWithTiesByIndex) {
  ResidualMatrix r(2, 4);
  r << 3, 1, 2, 1,  //
      0, 5, 4, 0.5;
  const auto top = TopRankedHypotheses(r, 3);
  EXPECT_EQ(top[0], (std::vector<int>{1, 3, 2}));
  EXPECT_EQ(top[1], (std::vector<int>{0, 3, 2}));
  EXPECT_EQ(TopRankedHypotheses(r, 10)[0].size(), 4u) << "k is capped by the hypotheses";
}

TEST(ClusterPreferences, GroupsPointsThatPreferTheSameHypotheses) {
  // Points 0-9 prefer hypotheses 0-5 in rotating orders, points 10-19 hypotheses 6-11; point
  // 20 prefers a mix, half of each: it must not glue the groups together.
  std::vector<std::vector<int>> preferences;
  for (int i = 0; i < 20; ++i) {
    const int base = i < 10 ? 0 : 6;
    std::vector<int> p;
    for (int r = 0; r < 6; ++r) p.push_back(base + (i + r) % 6);
    preferences.push_back(p);
  }
  preferences.push_back({0, 6, 1, 7, 2, 8});
  PreferenceClusteringOptions o;
  o.top_k = 6;
  const auto clusters = ClusterPreferences(preferences, 12, o);
  std::vector<int> cluster_of(21, -1);
  for (size_t k = 0; k < clusters.size(); ++k) {
    for (int i : clusters[k]) cluster_of[i] = int(k);
  }
  for (int i = 1; i < 10; ++i) EXPECT_EQ(cluster_of[i], cluster_of[0]) << i;
  for (int i = 11; i < 20; ++i) EXPECT_EQ(cluster_of[i], cluster_of[10]) << i;
  EXPECT_NE(cluster_of[0], cluster_of[10]);
  size_t total = 0;
  for (const auto& c : clusters) total += c.size();
  EXPECT_EQ(total, 21u) << "every point in exactly one cluster";
}

}  // namespace
}  // namespace mmvo
