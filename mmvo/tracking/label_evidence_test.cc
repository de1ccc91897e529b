#include "mmvo/tracking/label_evidence.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace mmvo {
namespace {

constexpr double kSigma = 0.01;  // [m], isotropic

Pose3 Shift(double x, double z) { return MakePose(Mat3::Identity(), Vec3(x, 0, z)); }

// `count` points around `centre` moved by `motion`, with isotropic noise.
void AddBody(const Vec3& centre, const Pose3& motion, int count, std::mt19937& rng,
             std::vector<Correspondence>* out) {
  std::uniform_real_distribution<double> spread(-0.5, 0.5);
  std::normal_distribution<double> noise(0.0, kSigma / std::sqrt(2.0));
  for (int i = 0; i < count; ++i) {
    const Vec3 from = centre + Vec3(spread(rng), spread(rng), spread(rng));
    const Vec3 to = motion * from + Vec3(noise(rng), noise(rng), noise(rng));
    out->push_back({from + Vec3(noise(rng), noise(rng), noise(rng)), to, kSigma, 0});
  }
}

// 200 background points (moving by `ground`) and 30 box points (moving by `box`), all in one
// cluster labelled static; the box's points vote for label 3.
struct Scene {
  std::vector<Correspondence> correspondences;
  KeyframePoints points;
};

Scene OneCluster(const Pose3& ground, const Pose3& box, uint32_t seed) {
  std::mt19937 rng(seed);
  Scene s;
  AddBody(Vec3(0, 0, 6), ground, 200, rng, &s.correspondences);
  AddBody(Vec3(1, 0, 3), box, 30, rng, &s.correspondences);
  s.points.correspondences = s.correspondences;
  s.points.cluster.assign(230, 0);
  s.points.cluster_label = {0};
  s.points.cluster_motion = {ground};
  s.points.voted.assign(230, 0);
  for (int i = 200; i < 230; ++i) s.points.voted[i] = 3;
  return s;
}

TEST(ResolveLabels, AFarMoverInsideTheStaticClusterKeepsItsLabel) {
  // 1.5 sigma apart per point: no single point can tell, the 30 together can.
  const Scene s = OneCluster(Shift(0, -0.1), Shift(0.015, -0.1), 1);
  const ResolvedLabels r = ResolveLabels(s.points, {});
  for (int i = 0; i < 200; ++i) ASSERT_EQ(r.labels[i], 0) << i;
  for (int i = 200; i < 230; ++i) EXPECT_EQ(r.labels[i], 3) << i;
  EXPECT_TRUE(r.distinct.at(3)) << "the box's points move apart in sum";
  const Vec3 centre(1, 0, 3);  // where the fit is best determined
  EXPECT_NEAR((r.motions.at(3) * centre - centre).x(), 0.015, 0.005);
}

// Points of a mover label that move like the ground (the mover stopped, or its label spread
// onto the ground) return to their cluster's label; re-identification brings a mover's label
// back when it moves again (reidentify.h).
TEST(ResolveLabels, AMoverLabelThatMovesLikeItsClusterReturnsToIt) {
  const Scene s = OneCluster(Shift(0, -0.1), Shift(0, -0.1), 2);
  const ResolvedLabels r = ResolveLabels(s.points, {});
  for (int i = 200; i < 230; ++i) EXPECT_EQ(r.labels[i], 0) << i;
  EXPECT_FALSE(r.distinct.at(3)) << "the same motion as the ground's";
}

// A confirmed mover that stands still keeps the points its motion gave it; the points its
// neighbours gave it (kNN, not verified) return to the cluster.
TEST(ResolveLabels, AConfirmedMoverStandingStillKeepsItsVerifiedPoints) {
  Scene s = OneCluster(Shift(0, -0.1), Shift(0, -0.1), 2);
  s.points.still_keeps = {3};
  s.points.voted_verified.assign(230, 1);
  for (int i = 220; i < 230; ++i) s.points.voted_verified[i] = 0;
  const ResolvedLabels r = ResolveLabels(s.points, {});
  EXPECT_FALSE(r.distinct.at(3)) << "the same motion as the ground's";
  for (int i = 200; i < 220; ++i) EXPECT_EQ(r.labels[i], 3) << i;
  for (int i = 220; i < 230; ++i) EXPECT_EQ(r.labels[i], 0) << i;
  for (int i = 0; i < 220; ++i) EXPECT_EQ(r.verified[i], 1) << i;
  LabelEvidenceOptions off;
  off.keep_still_movers = 0;
  for (int i = 200; i < 220; ++i) EXPECT_EQ(ResolveLabels(s.points, off).labels[i], 0) << i;
  s.points.voted_verified.resize(10);
  EXPECT_THROW(ResolveLabels(s.points, {}), std::invalid_argument) << "one flag per point";
}

TEST(ResolveLabels, AnOutlierOfTheSegmentationKeepsItsHistory) {
  Scene s = OneCluster(Shift(0, -0.1), Shift(0, -0.1), 6);
  s.points.cluster[210] = -1;
  EXPECT_EQ(ResolveLabels(s.points, {}).labels[210], 3);
}

TEST(ResolveLabels, AWrongMatchOfAMoverReturnsToItsCluster) {
  // The box moves 0.3 m sideways; one background point carries the box's label by mistake.
  Scene s = OneCluster(Shift(0, -0.1), Shift(0.3, -0.1), 3);
  s.points.voted[17] = 3;
  const ResolvedLabels r = ResolveLabels(s.points, {});
  EXPECT_EQ(r.labels[17], 0) << "it fits the ground, not the box";
  EXPECT_EQ(r.labels[210], 3);
}

TEST(ResolveLabels, StaticPointsInANewClusterTakeItsLabel) {
  // The box was static until now; the segmentation puts it in a cluster that starts label 5.
  Scene s = OneCluster(Shift(0, -0.1), Shift(0.3, -0.1), 4);
  for (int i = 200; i < 230; ++i) s.points.voted[i] = 0, s.points.cluster[i] = 1;
  s.points.cluster_label = {0, 5};
  s.points.cluster_motion = {Shift(0, -0.1), Shift(0.3, -0.1)};
  s.points.voted[3] = -1;    // a new point of the background: its cluster decides
  s.points.cluster[4] = -1;  // an outlier without history: no label
  s.points.voted[4] = -1;
  const ResolvedLabels r = ResolveLabels(s.points, {});
  EXPECT_EQ(r.labels[220], 5);
  EXPECT_EQ(r.labels[3], 0);
  EXPECT_EQ(r.labels[4], -1);
  EXPECT_TRUE(r.distinct.empty()) << "no mover label voted";
}

TEST(ResolveLabels, AKnownMoversClusterTakesOnlyPointsThatFitItClearlyBetter) {
  // The segmentation put 20 ground points (static history) and the box (label 3) in one cluster
  // with the box's motion: the ground points fit the ground's own cluster, and stay static.
  Scene s = OneCluster(Shift(0, -0.1), Shift(0.3, -0.1), 7);
  s.points.cluster_label = {0, 3};
  s.points.cluster_motion = {Shift(0, -0.1), Shift(0.3, -0.1)};
  for (int i = 200; i < 230; ++i) s.points.cluster[i] = 1;
  for (int i = 0; i < 20; ++i) s.points.cluster[i] = 1;
  const ResolvedLabels r = ResolveLabels(s.points, {});
  for (int i = 0; i < 20; ++i) EXPECT_EQ(r.labels[i], 0) << i;
  for (int i = 200; i < 230; ++i) EXPECT_EQ(r.labels[i], 3) << i;
}

TEST(ResolveLabels, AMoverKeepsItsPointsInAnotherMoversCluster) {
  // Label 3's box moves 0.3 m sideways, label 8's points are in the cluster too: its motion
  // (0.1 m) fits them no better than their own.
  Scene s = OneCluster(Shift(0, -0.1), Shift(0.3, -0.1), 8);
  s.points.cluster_label = {0, 8};
  s.points.cluster_motion = {Shift(0, -0.1), Shift(0.1, -0.1)};
  for (int i = 200; i < 230; ++i) s.points.cluster[i] = 1;
  for (int i = 0; i < 10; ++i) s.points.voted[i] = 8, s.points.cluster[i] = 1;
  const ResolvedLabels r = ResolveLabels(s.points, {});
  for (int i = 200; i < 230; ++i) EXPECT_EQ(r.labels[i], 3) << i;
}

TEST(ResolveLabels, RefusesInconsistentInput) {
  Scene s = OneCluster(Shift(0, -0.1), Shift(0, -0.1), 5);
  s.points.voted.pop_back();
  EXPECT_THROW(ResolveLabels(s.points, {}), std::invalid_argument);
  s = OneCluster(Shift(0, -0.1), Shift(0, -0.1), 5);
  s.points.cluster[0] = 4;
  EXPECT_THROW(ResolveLabels(s.points, {}), std::invalid_argument);
  LabelEvidenceOptions bad;
  bad.min_points = 2;
  EXPECT_NE(bad.Check(), "");
}

}  // namespace
}  // namespace mmvo
