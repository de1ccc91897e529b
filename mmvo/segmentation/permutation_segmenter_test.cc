#include "mmvo/segmentation/permutation_segmenter.h"

#include <gtest/gtest.h>

#include <map>

#include "mmvo/segmentation/j_linkage.h"
#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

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
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.0, 0.0, 0.0));
  const Segmentation s = PermutationSegmenter().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
  for (size_t i = 0; i < c.labels.size(); ++i) {
    ASSERT_TRUE(s.motions[s.labels[i]].isApprox(c.motions[c.labels[i]], 1e-8)) << i;
  }
}

TEST(PermutationSegmenter, StereoNoiseAndOutliers) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.003, 0.0003, 0.2));
  const Segmentation s = PermutationSegmenter().Segment(c.correspondences);
  EXPECT_EQ(s.motions.size(), 3u);
  const int wrong = Misclassified(c.labels, s.labels);
  EXPECT_LE(wrong, int(c.labels.size()) / 50)
      << wrong << " of " << c.labels.size() << " points misclassified, more than 2 %";
}

TEST(PermutationSegmenter, PointOrderAndSeedOfTheCallerDoNotMatter) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.003, 0.0003, 0.1));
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

TEST(PermutationSegmenter, TwoInstancesGiveTheSameBytes) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.003, 0.0003, 0.1));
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
  o = {};
  o.selection.spatial_neighbours = o.sampling.neighbours + 1;  // more than the sampler finds
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
  o = {};
  o.selection.spatial_prior_weight = 0;
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
  o = {};
  o.selection.assign_chi2 = 0;
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
  o = {};
  o.selection.spatial_neighbours = 0;  // the spatial prior off
  EXPECT_NO_THROW(PermutationSegmenter{o});
  o = {};
  o.lost.min_share = 0;
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
  o = {};
  o.lost.max_growth = 0.9;
  EXPECT_THROW(PermutationSegmenter{o}, std::invalid_argument);
}

TEST(OfferLostMotions, AddsTheMotionsNoClusterReproduces) {
  Segmentation previous;
  previous.motions.assign(2, Pose3::Identity());
  previous.labels.assign(125, Segmentation::kOutlier);
  for (int i = 0; i < 120; ++i) previous.labels[i] = i < 100 ? 0 : 1;
  auto range = [](int first, int end) {
    std::vector<int> r;
    for (int i = first; i < end; ++i) r.push_back(i);
    return r;
  };
  // One cluster swallowed the box (and the outliers): it reproduces the ground (100 of its
  // 100 points, 125 in all = 1.25 times) but not the box (125 points for its 20).
  std::vector<int> swallowed = range(0, 125);
  std::reverse(swallowed.begin(), swallowed.end());
  std::vector<std::vector<int>> clusters{swallowed};
  OfferLostMotions(previous, {}, &clusters);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], swallowed) << "the clusters given stay as they were";
  EXPECT_EQ(clusters[1], range(100, 120)) << "the box, offered again";
  // Two clusters that are the two motions, one missing 4 box points: nothing to add.
  clusters = {range(0, 100), range(104, 120)};
  OfferLostMotions(previous, {}, &clusters);
  EXPECT_EQ(clusters.size(), 2u);
  // A cluster holding 3 of 4 of the box (less than 80 %) does not reproduce it.
  clusters = {range(0, 100), range(105, 120)};
  OfferLostMotions(previous, {}, &clusters);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[2], range(100, 120));
}

TEST(JLinkage, NoiseFreeMotionsAreRecoveredExactly) {
  const auto c = MakeSyntheticCase(ThreeMotionScene(0.0, 0.0, 0.0));
  const Segmentation s = JLinkage().Segment(c.correspondences);
  ASSERT_EQ(s.motions.size(), 3u);
  EXPECT_TRUE(SamePartition(s.labels, c.labels));
}

}  // namespace
}  // namespace mmvo
