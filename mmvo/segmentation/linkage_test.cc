#include "mmvo/segmentation/linkage.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace mmvo {
namespace {

// Preferences given by a table of distances; a merged cluster keeps the larger of its two
// distances to every other cluster (a toy rule: real intersections can also bring clusters
// closer, as SoftPreferences tests against a plain loop).
struct TablePreferences {
  std::vector<std::vector<float>> distance;
  std::vector<std::pair<int, int>> merges;
  float Distance(int a, int b) const { return distance[a][b]; }
  void IntersectInto(int keep, int gone) {
    merges.push_back({keep, gone});
    for (size_t k = 0; k < distance.size(); ++k) {
      const float d = std::max(distance[keep][k], distance[gone][k]);
      distance[keep][k] = distance[k][keep] = d;
    }
  }
};

TEST(Agglomerate, MergesTheClosestPairFirstUntilNoneShareAHypothesis) {
  // Points 0 and 2 are closest, then 1 and 3; 4 shares nothing with anyone. After both
  // merges, {0, 2} and {1, 3} are max(0.9, 1, 0.8, 0.95) = 1 apart: they stay apart.
  TablePreferences p;
  p.distance = {{0, 0.9f, 0.1f, 1, 1},
                {0.9f, 0, 0.8f, 0.3f, 1},
                {0.1f, 0.8f, 0, 0.95f, 1},
                {1, 0.3f, 0.95f, 0, 1},
                {1, 1, 1, 1, 0}};
  const auto clusters = Agglomerate(p, 5);
  ASSERT_EQ(p.merges.size(), 2u);
  EXPECT_EQ(p.merges[0], (std::pair<int, int>{0, 2}));
  EXPECT_EQ(p.merges[1], (std::pair<int, int>{1, 3}));
  EXPECT_EQ(clusters, (std::vector<std::vector<int>>{{0, 2}, {1, 3}, {4}}));
}

TEST(Agglomerate, DisjointPreferencesStayApart) {
  TablePreferences p;
  p.distance = {{0, 1, 1}, {1, 0, 1}, {1, 1, 0}};
  EXPECT_EQ(Agglomerate(p, 3), (std::vector<std::vector<int>>{{0}, {1}, {2}}));
  EXPECT_TRUE(p.merges.empty());
}

TEST(ClustersToMotions, LargestFirstAndSmallClustersAreOutliers) {
  // Points 0-7 moved 0.1 m along z, 8-14 along x, 15-18 along y.
  std::vector<Correspondence> c;
  for (int i = 0; i < 19; ++i) {
    const Vec3 p(0.1 * (i % 4), 0.1 * (i / 4), 2 + 0.05 * (i % 3));
    const Vec3 shift = i < 8 ? Vec3(0, 0, 0.1) : i < 15 ? Vec3(0.1, 0, 0) : Vec3(0, 0.1, 0);
    c.push_back({p, p + shift, 0.01});
  }
  const std::vector<int> z_body{0, 1, 2, 3, 4, 5, 6, 7}, x_body{8, 9, 10, 11, 12, 13, 14};
  const Segmentation s = ClustersToMotions(c, {{15, 16, 17, 18}, x_body, z_body}, 6);
  ASSERT_EQ(s.motions.size(), 2u);
  EXPECT_NEAR(s.motions[0].translation().z(), 0.1, 1e-9) << "the largest cluster first";
  EXPECT_NEAR(s.motions[1].translation().x(), 0.1, 1e-9);
  std::vector<int> expected(19, Segmentation::kOutlier);
  for (int i : z_body) expected[i] = 0;
  for (int i : x_body) expected[i] = 1;
  EXPECT_EQ(s.labels, expected) << "the 4-point cluster is below 6 points: outliers";
}

}  // namespace
}  // namespace mmvo
