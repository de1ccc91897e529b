#include "mmvo/tracking/motion_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

namespace mmvo {
namespace {

constexpr double kSigma = 0.01;  // [m], isotropic

Pose3 Robot() {
  return MakePose(Eigen::AngleAxisd(0.02, Vec3::UnitY()).toRotationMatrix(), Vec3(0.01, 0, -0.1));
}

// `count` points uniformly in the box centre +- half_size, moved by `motion`, with noise.
void AddBody(const Vec3& centre, const Vec3& half_size, const Pose3& motion, int count,
             std::mt19937& rng, std::vector<Correspondence>* out) {
  std::uniform_real_distribution<double> spread(-1, 1);
  std::normal_distribution<double> noise(0.0, kSigma / std::sqrt(2.0));
  for (int i = 0; i < count; ++i) {
    const Vec3 from = centre + half_size.cwiseProduct(Vec3(spread(rng), spread(rng), spread(rng)));
    const Vec3 to = motion * from + Vec3(noise(rng), noise(rng), noise(rng));
    out->push_back({from + Vec3(noise(rng), noise(rng), noise(rng)), to, kSigma, 0});
  }
}

// A wide static background (600 points, 8 m x 3 m x 4 m) and, when box_shift is not zero, a
// 0.8 m box of 40 points 3 m ahead that moves by box_shift on top of the robot's motion.
std::vector<Correspondence> Scene(const Vec3& box_shift, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Correspondence> c;
  AddBody(Vec3(0, 0, 6), Vec3(4, 1.5, 2), Robot(), 600, rng, &c);
  const Pose3 box = MakePose(Mat3::Identity(), box_shift) * Robot();
  AddBody(Vec3(0.5, 0, 3), Vec3(0.4, 0.4, 0.4), box, 40, rng, &c);
  return c;
}

std::vector<int> All(size_t n) {
  std::vector<int> all(n);
  for (size_t i = 0; i < n; ++i) all[i] = int(i);
  return all;
}

TEST(MotionScan, FindsABoxEachOfWhosePointsIsWithinNoise) {
  // 2 cm, two sigma of one point's difference: no point alone moves apart (residual^2 about 4,
  // far below the segmentation's inlier bound), 40 together do.
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Correspondence> c = Scene(Vec3(0, 0, 0.02), seed);
    const std::vector<ScannedMover> movers = ScanForMovers(c, All(c.size()), Robot(), {});
    ASSERT_EQ(movers.size(), 1u) << "seed " << seed;
    int in_box = 0;
    for (int i : movers[0].members) in_box += i >= 600;
    EXPECT_EQ(in_box, int(movers[0].members.size())) << "background points in the group";
    EXPECT_GE(in_box, 30) << "seed " << seed;
    EXPECT_NEAR(movers[0].motion.translation().z() - Robot().translation().z(), 0.02, 0.01);
    EXPECT_GT(movers[0].gain_chi2, 40);
  }
}

TEST(MotionScan, AStaticSceneHasNoMover) {
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    const std::vector<Correspondence> c = Scene(Vec3::Zero(), seed);
    EXPECT_TRUE(ScanForMovers(c, All(c.size()), Robot(), {}).empty()) << "seed " << seed;
  }
}

TEST(MotionScan, OnlyTheCandidatesAreScanned) {
  const std::vector<Correspondence> c = Scene(Vec3(0, 0, 0.02), 3);
  std::vector<int> background(600);
  for (int i = 0; i < 600; ++i) background[i] = i;
  EXPECT_TRUE(ScanForMovers(c, background, Robot(), {}).empty());
}

TEST(MotionScan, AWideGroupIsNoObject) {
  MotionScanOptions o;
  o.max_extent_m = 0.5;  // below the box's 1.4 m diagonal
  const std::vector<Correspondence> c = Scene(Vec3(0, 0, 0.02), 2);
  EXPECT_TRUE(ScanForMovers(c, All(c.size()), Robot(), o).empty());
}

TEST(MotionScan, MovesApartWantsTheMinimumGain) {
  const std::vector<Correspondence> c = Scene(Vec3(0, 0, 0.02), 4);
  std::vector<int> box;
  for (int i = 600; i < 640; ++i) box.push_back(i);
  Pose3 own;
  double gain = 0;
  EXPECT_TRUE(MovesApart(c, box, Robot(), {}, &own, &gain));
  MotionScanOptions strict;
  strict.min_gain_chi2 = gain + 1;
  EXPECT_FALSE(MovesApart(c, box, Robot(), strict, &own));
  EXPECT_FALSE(MovesApart(c, std::vector<int>{600, 601}, Robot(), {}, &own));  // too few
}

TEST(MotionScan, FitStaticMotionIgnoresAMover) {
  // The box moves 20 cm: a fit to every point is pulled, the refit on inliers is not.
  const std::vector<Correspondence> c = Scene(Vec3(0.2, 0, 0), 5);
  Pose3 motion;
  ASSERT_TRUE(FitStaticMotion(c, All(c.size()), 16.27, &motion));
  EXPECT_LT((motion.translation() - Robot().translation()).norm(), 0.003);
  EXPECT_FALSE(FitStaticMotion(c, std::vector<int>{0, 1}, 16.27, &motion));
}

TEST(MotionScan, AMoverGrowsOverTheStaticPointsThatMoveWithIt) {
  // The box moves 5 cm (25 residual^2 per point under the static motion); its first 5 points
  // are known, the other 35 are labelled static. Background points do not fit its motion.
  const std::vector<Correspondence> c = Scene(Vec3(0, 0, 0.05), 3);
  const Pose3 box = MakePose(Mat3::Identity(), Vec3(0, 0, 0.05)) * Robot();
  const std::vector<int> known = {600, 601, 602, 603, 604};
  std::vector<int> rest;
  for (int i = 0; i < int(c.size()); ++i) {
    if (i > 604 || i < 600) rest.push_back(i);
  }
  const std::vector<int> grown = GrowMover(c, known, rest, box, Robot(), {});
  EXPECT_GE(grown.size(), 30u) << "most of the box's other 35 points";
  for (int i : grown) EXPECT_GE(i, 605) << "a background point joined";
  EXPECT_TRUE(std::is_sorted(grown.begin(), grown.end()));
  MotionScanOptions none;
  none.grow_rounds = 0;
  EXPECT_TRUE(GrowMover(c, known, rest, box, Robot(), none).empty());
  // A mover far from the box's points takes none of them, though they fit its motion.
  const std::vector<int> far = {0};
  MotionScanOptions near;
  near.neighbour_radius_m = 0.01, near.neighbour_radius_per_m = 0;
  EXPECT_TRUE(GrowMover(c, far, rest, box, Robot(), near).empty());
}

// A box turning in place (0.2 rad about its vertical axis, on top of the robot's motion) under
// whose label a patch of the background 2 m behind it was put: the patch moves with the static
// world and is shed; the box's own points stay, also those at its axis, which both motions fit.
TEST(MotionScan, ShedStaticGivesBackTheBackgroundUnderAMoversLabel) {
  std::mt19937 rng(7);
  std::vector<Correspondence> c;
  const Vec3 axis_at(0.5, 0, 3);
  const Pose3 turn =
      MakePose(Mat3::Identity(), axis_at) *
      MakePose(Eigen::AngleAxisd(0.2, Vec3::UnitY()).toRotationMatrix(), Vec3::Zero()) *
      MakePose(Mat3::Identity(), -axis_at);
  const Pose3 box = Robot() * turn;
  AddBody(axis_at, Vec3(0.4, 0.4, 0.4), box, 40, rng, &c);              // 0-39
  AddBody(Vec3(0.5, 0, 5), Vec3(0.3, 0.3, 0.1), Robot(), 10, rng, &c);  // 40-49, fixed
  AddBody(axis_at, Vec3(0.01, 0.3, 0.01), box, 5, rng, &c);             // 50-54, at the axis
  const std::vector<int> label = All(c.size());
  const std::vector<int> shed = ShedStatic(c, label, box, Robot(), {});
  std::vector<int> background(10);
  std::iota(background.begin(), background.end(), 40);
  EXPECT_EQ(shed, background);
  MotionScanOptions none;
  none.shed_margin_chi2 = 0;
  EXPECT_TRUE(ShedStatic(c, label, box, Robot(), none).empty());
  // A mover that moves as the static world does (it stands still) sheds nothing.
  EXPECT_TRUE(ShedStatic(c, label, Robot(), Robot(), {}).empty());
  EXPECT_THROW(ShedStatic(c, std::vector<int>{int(c.size())}, box, Robot(), {}),
               std::invalid_argument);
}

TEST(MotionScan, RejectsBadInput) {
  const std::vector<Correspondence> c = Scene(Vec3::Zero(), 1);
  MotionScanOptions o;
  o.min_points = 2;
  EXPECT_THROW(ScanForMovers(c, All(c.size()), Robot(), o), std::invalid_argument);
  EXPECT_THROW(ScanForMovers(c, std::vector<int>{int(c.size())}, Robot(), {}),
               std::invalid_argument);
  EXPECT_FALSE(MotionScanOptions{}.Check().size());
}

}  // namespace
}  // namespace mmvo
