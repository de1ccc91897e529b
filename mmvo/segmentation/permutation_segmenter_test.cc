#include "mmvo/segmentation/permutation_segmenter.h"

#include <gtest/gtest.h>

#include <map>

#include "mmvo/segmentation/j_linkage.h"
#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

// A background seen by a camera that moves 0.2 m and turns 2 degrees, plus two boxes with
// their own clearly different motions; stereo-like noise (along the ray 10x across).
SyntheticSegmentationOptions ThreeMotions(double sigma_at_1m, double outliers) {
  SyntheticSegmentationOptions o;
  o.motions = {{400, Vec3(0, 0, 6), 3.0, Vec3(0.02, 0, -0.2), Vec3(0, 0.035, 0)},
               {120, Vec3(-1.5, 0.3, 3), 0.4, Vec3(0.3, 0, 0.1), Vec3(0, -0.1, 0)},
               {80, Vec3(1.2, 0.2, 4), 0.4, Vec3(-0.1, 0, 0.4), Vec3(0.05, 0.2, 0)}};
  o.sigma_at_1m = sigma_at_1m;
  o.lateral_sigma_at_1m = sigma_at_1m / 10;
  o.outlier_share = outliers;
  return o;
}

// Points whose label differs from the truth after mapping each found motion to the true
// motion it shares most points with (outliers must be found as outliers).
int Misclassified(const std::vector<int>& truth, const std::vector<int>& found) {
  std::map<int, std::map<int, int>> shared;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (found[i] >= 0) ++shared[found[i]][truth[i]];
  }
  std::map<int, int> mapped;
  for (const auto& [label, counts] : shared) {
    int best = -2, most = -1;
    for (const auto& [t, n] : counts) {
      if (n > most) most = n, best = t;
    }
    mapped[label] = best;
  }
  int wrong = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    wrong += (found[i] < 0 ? -1 : mapped[found[i]]) != truth[i];
  }
  return wrong;
}

TEST(PermutationSegmenter, NoiseFreeMotionsAreRecoveredExactly) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.0, 0.0));
  const Segmentation s = PermutationSegmenter().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
  for (size_t i = 0; i < c.labels.size(); ++i) {
    ASSERT_TRUE(s.motions[s.labels[i]].isApprox(c.motions[c.labels[i]], 1e-8)) << i;
  }
}

TEST(PermutationSegmenter, StereoNoiseAndOutliers) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.003, 0.2));
  const Segmentation s = PermutationSegmenter().Segment(c.correspondences);
  EXPECT_EQ(s.motions.size(), 3u);
  const int wrong = Misclassified(c.labels, s.labels);
  EXPECT_LE(wrong, int(c.labels.size()) / 50)
      << wrong << " of " << c.labels.size() << " points misclassified, more than 2 %";
}

TEST(PermutationSegmenter, PointOrderAndSeedOfTheCallerDoNotMatter) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.003, 0.1));
  std::vector<int> order(c.correspondences.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int((i * 7919) % order.size());
  std::vector<Correspondence> shuffled;
  for (int i : order) shuffled.push_back(c.correspondences[i]);
  const PermutationSegmenter segmenter;
  const Segmentation original = segmenter.Segment(c.correspondences);
  const Segmentation permuted = segmenter.Segment(shuffled);
  std::vector<int> back(order.size());
  for (size_t k = 0; k < order.size(); ++k) back[order[k]] = permuted.labels[k];
  EXPECT_TRUE(SamePartition(original.labels, back)) << "the same partition in any order";
  // Labels are numbered by first appearance, so relabelling the input changes nothing else.
  int next = 0;
  for (int label : original.labels) {
    if (label < 0) continue;
    EXPECT_LE(label, next);
    next = std::max(next, label + 1);
  }
}

TEST(PermutationSegmenter, DegenerateInputGivesAClearResult) {
  const PermutationSegmenter segmenter;
  EXPECT_TRUE(segmenter.Segment({}).motions.empty());
  const std::vector<Correspondence> two{{Vec3(0, 0, 1), Vec3(0, 0, 1)},
                                        {Vec3(1, 0, 1), Vec3(1, 0, 1)}};
  const Segmentation s2 = segmenter.Segment(two);
  EXPECT_TRUE(s2.motions.empty());
  EXPECT_EQ(s2.labels, (std::vector<int>{-1, -1}));
  std::vector<Correspondence> line;
  for (int i = 0; i < 30; ++i) line.push_back({Vec3(0.1 * i, 0, 2), Vec3(0.1 * i, 0, 2.2)});
  const Segmentation s3 = segmenter.Segment(line);
  EXPECT_TRUE(s3.motions.empty()) << "collinear points fix no rotation";
  EXPECT_EQ(s3.labels, std::vector<int>(30, -1));
  SyntheticSegmentationOptions one;
  one.motions = {{100, Vec3(0, 0, 3), 1.0, Vec3(0, 0, -0.1), Vec3(0, 0.02, 0)}};
  one.sigma_at_1m = 0.003;
  const auto c = MakeSyntheticCase(one);
  const Segmentation s1 = segmenter.Segment(c.correspondences);
  ASSERT_EQ(s1.motions.size(), 1u);
  EXPECT_EQ(std::count(s1.labels.begin(), s1.labels.end(), 0), 100);
}

TEST(PermutationSegmenter, TwoInstancesGiveTheSameBytes) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.003, 0.1));
  const Segmentation a = PermutationSegmenter().Segment(c.correspondences);
  const Segmentation b = PermutationSegmenter().Segment(c.correspondences);
  EXPECT_EQ(a.labels, b.labels);
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (size_t k = 0; k < a.motions.size(); ++k) {
    EXPECT_EQ(a.motions[k].matrix(), b.motions[k].matrix());
  }
}

TEST(PermutationSegmenter, OptionsAreChecked) {
  PermutationSegmenterOptions o;
  o.hypotheses = 0;
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
  o = {};
  o.clustering.link_similarity = 0.9;  // above the core similarity
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
}

TEST(JLinkage, NoiseFreeMotionsAreRecoveredExactly) {
  const auto c = MakeSyntheticCase(ThreeMotions(0.0, 0.0));
  const Segmentation s = JLinkage().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
}

TEST(JLinkage, DegenerateInputGivesAClearResult) {
  const JLinkage j;
  EXPECT_TRUE(j.Segment({}).motions.empty());
  std::vector<Correspondence> line;
  for (int i = 0; i < 30; ++i) line.push_back({Vec3(0.1 * i, 0, 2), Vec3(0.1 * i, 0, 2.2)});
  EXPECT_TRUE(j.Segment(line).motions.empty());
}

}  // namespace
}  // namespace mmvo
