#include "mmvo/tracking/cluster_association.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

const auto kNever = [](int, int) { return false; };

ClusterEvidence Cluster(int points, std::map<int, double> votes) { return {points, votes}; }

TEST(AssociateClusters, PermutedClustersFindTheirLabels) {
  // The segmenter numbers its clusters at random; each carries most votes of one label.
  const std::vector<ClusterEvidence> clusters = {Cluster(40, {{7, 35}, {0, 3}}),
                                                 Cluster(500, {{0, 480}, {7, 5}}),
                                                 Cluster(60, {{3, 50}, {0, 6}})};
  const std::vector<ClusterLabel> a = AssociateClusters(clusters, {0, 3, 7}, kNever, {});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].label, 7);
  EXPECT_EQ(a[1].label, 0);
  EXPECT_EQ(a[2].label, 3);
  for (const ClusterLabel& c : a) EXPECT_FALSE(c.merged);
}

TEST(AssociateClusters, AClusterWithoutHistoryIsANewLabelWhenLargeEnough) {
  ClusterAssociationOptions o;
  o.min_new_label_points = 15;
  const std::vector<ClusterEvidence> clusters = {Cluster(500, {{0, 490}}), Cluster(30, {}),
                                                 Cluster(14, {}), Cluster(40, {{0, 4}})};
  const std::vector<ClusterLabel> a = AssociateClusters(clusters, {0}, kNever, o);
  EXPECT_EQ(a[0].label, 0);
  EXPECT_EQ(a[1].label, ClusterLabel::kNew) << "no votes, 30 points";
  EXPECT_EQ(a[2].label, ClusterLabel::kNone) << "no votes, 14 points: too small to be a motion";
  EXPECT_EQ(a[3].label, ClusterLabel::kNew) << "4 votes in all: too few to continue a label";
}

// A mover absorbed into the static label while it stood still now separates: its points vote
// static, but its motion is not the static world's, so it is new; a piece of the background
// that the segmentation split off moves with the background and stays static.
TEST(AssociateClusters, LeftOverClustersMergeOnlyWhenTheyMoveWithTheLabel) {
  const std::vector<ClusterEvidence> clusters = {Cluster(400, {{0, 390}}), Cluster(80, {{0, 75}}),
                                                 Cluster(60, {{0, 58}})};
  // Cluster 2 moves with cluster 0 (the background), cluster 1 does not.
  const auto same = [](int a, int b) { return (a == 2 && b == 0) || (a == 0 && b == 2); };
  const std::vector<ClusterLabel> a = AssociateClusters(clusters, {0}, same, {});
  EXPECT_EQ(a[0].label, 0);
  EXPECT_FALSE(a[0].merged);
  EXPECT_EQ(a[1].label, ClusterLabel::kNew);
  EXPECT_EQ(a[2].label, 0);
  EXPECT_TRUE(a[2].merged);
}

// The share counts the votes cast: points matched nowhere in the window do not vote against.
TEST(AssociateClusters, TheShareIsOfTheVotesCast) {
  const std::vector<ClusterEvidence> clusters = {Cluster(500, {{0, 120}, {3, 10}}),
                                                 Cluster(60, {{3, 8}, {0, 2}})};
  const std::vector<ClusterLabel> a = AssociateClusters(clusters, {0, 3}, kNever, {});
  EXPECT_EQ(a[0].label, 0) << "120 of 130 votes, though 500 points";
  EXPECT_EQ(a[1].label, 3) << "8 of 10 votes";
  ClusterAssociationOptions strict;
  strict.min_share = 0.95;
  EXPECT_EQ(AssociateClusters({clusters[0]}, {0, 3}, kNever, strict)[0].label, ClusterLabel::kNew)
      << "alone, 120 / 130 = 0.92 is below 0.95";
  EXPECT_EQ(AssociateClusters(clusters, {0, 3}, kNever, strict)[0].label, 0)
      << "the votes for 3 are the other cluster's";
}

// A box labelled 1 a key frame ago, static before: its points still carry as many static votes
// as votes for 1. The background takes the static label, so the box's share is counted among
// the labels left: it continues 1 rather than becoming a third label.
TEST(AssociateClusters, AMoverKeepsItsLabelWhileItsStaticVotesFade) {
  const std::vector<ClusterEvidence> clusters = {Cluster(335, {{0, 166}, {1, 0.4}}),
                                                 Cluster(179, {{0, 57}, {1, 56}})};
  const std::vector<ClusterLabel> a = AssociateClusters(clusters, {0, 1}, kNever, {});
  EXPECT_EQ(a[0].label, 0);
  EXPECT_EQ(a[1].label, 1);
}

TEST(AssociateClusters, RetiredLabelsAreNotContinued) {
  // Label 4 is not live any more: its old points' votes make no claim.
  const std::vector<ClusterEvidence> clusters = {Cluster(500, {{0, 480}}), Cluster(50, {{4, 45}})};
  const std::vector<ClusterLabel> a = AssociateClusters(clusters, {0}, kNever, {});
  EXPECT_EQ(a[1].label, ClusterLabel::kNew);
  EXPECT_TRUE(AssociateClusters({}, {0}, kNever, {}).empty());
  ClusterAssociationOptions bad;
  bad.min_share = 0;
  EXPECT_THROW(AssociateClusters(clusters, {0}, kNever, bad), std::invalid_argument);
}

TEST(StaticCluster, TheWidestClusterNotTheLargest) {
  // A near box holds more points than the background behind it but spans 1.5 m, not 9.
  const std::vector<ClusterEvidence> clusters = {Cluster(600, {}), Cluster(450, {})};
  EXPECT_EQ(StaticCluster({1.5, 9.0}, clusters), 1);
  EXPECT_EQ(StaticCluster({4.0, 4.0}, clusters), 0) << "a tie goes to the larger cluster";
  EXPECT_EQ(StaticCluster({}, {}), -1);
  EXPECT_THROW(StaticCluster({1}, clusters), std::invalid_argument);
}

TEST(CarriedCandidate, TheCandidateMostOfTheGroupCarried) {
  // Features 0-9 of a key frame; what their window votes continue: static (0), candidates 4
  // and 7, a confirmed mover 2, none (-1).
  const std::vector<int> carried = {0, 4, 4, 4, 7, 7, 2, 2, 2, -1};
  // Of the group 1-6, three carried candidate 4 and two candidate 7: 4, with half of the group.
  EXPECT_EQ(CarriedCandidate({1, 2, 3, 4, 5, 6}, carried, {4, 7}, 0.33), 4);
  EXPECT_EQ(CarriedCandidate({1, 2, 3, 4, 5, 6}, carried, {4, 7}, 0.6), -1) << "3 of 6 < 60 %";
  // Mover 2 is no candidate: its features do not count.
  EXPECT_EQ(CarriedCandidate({0, 6, 7, 8, 9}, carried, {4, 7}, 0.1), -1);
  EXPECT_EQ(CarriedCandidate({3, 4}, carried, {4, 7}, 0.5), 4) << "a tie goes to the lower";
  EXPECT_EQ(CarriedCandidate({}, carried, {4}, 0.33), -1);
  EXPECT_THROW(CarriedCandidate({10}, carried, {4}, 0.33), std::out_of_range);
}

}  // namespace
}  // namespace mmvo
