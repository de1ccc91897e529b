#include "mmvo/frontend/descriptor_matcher.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

// A descriptor whose first `bits` bits are set: the distance between two of them is the
// difference of their bit counts.
Descriptor Bits(int bits) {
  Descriptor d{};
  for (int b = 0; b < bits; ++b) d[b / 64] |= uint64_t{1} << (b % 64);
  return d;
}

FrameFeature Feature(double u, double v, int bits, bool stereo = true) {
  FrameFeature f;
  f.pixel = Vec2(u, v);
  f.u_right = stereo ? u - 10 : -1;
  f.descriptor = Bits(bits);
  return f;
}

StereoFrame Frame(std::vector<FrameFeature> features) {
  StereoFrame frame;
  frame.features = std::move(features);
  return frame;
}

TEST(MatchFeatures, FindsEachFeatureWhereverItIsListed) {
  // Descriptors 0, 100 and 200 bits apart are unambiguous; the second frame lists them in
  // another order and a few pixels away.
  const StereoFrame a =
      Frame({Feature(100, 100, 0), Feature(200, 100, 100), Feature(300, 100, 200)});
  const StereoFrame b =
      Frame({Feature(303, 101, 200), Feature(102, 99, 0), Feature(201, 104, 100)});
  const std::vector<FeatureMatch> m = MatchFeatures(a, b, {});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].from, 0);
  EXPECT_EQ(m[0].to, 1);
  EXPECT_EQ(m[1].from, 1);
  EXPECT_EQ(m[1].to, 2);
  EXPECT_EQ(m[2].from, 2);
  EXPECT_EQ(m[2].to, 0);
}

TEST(MatchFeatures, DistanceCapRejectsAPoorBestMatch) {
  const StereoFrame a = Frame({Feature(100, 100, 0)});
  DescriptorMatchOptions o;
  o.max_hamming = 50;
  EXPECT_EQ(MatchFeatures(a, Frame({Feature(100, 100, 50)}), o).size(), 1u) << "50 bits: kept";
  EXPECT_TRUE(MatchFeatures(a, Frame({Feature(100, 100, 51)}), o).empty()) << "51 bits: cut";
}

TEST(MatchFeatures, RatioTestRejectsAnAmbiguousMatch) {
  // Best at 20 bits, second best at 26: 20 < 0.75 * 26 = 19.5 fails, so no match; with the
  // second at 27 (20 < 20.25) the match is kept.
  const StereoFrame a = Frame({Feature(100, 100, 0)});
  EXPECT_TRUE(MatchFeatures(a, Frame({Feature(100, 100, 20), Feature(110, 100, 26)}), {}).empty());
  const auto kept = MatchFeatures(a, Frame({Feature(100, 100, 20), Feature(110, 100, 27)}), {});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].to, 0);
}

TEST(MatchFeatures, FlowGateIgnoresCandidatesTooFarAway) {
  const StereoFrame a = Frame({Feature(100, 100, 0)});
  DescriptorMatchOptions o;
  o.max_flow_px = 60;
  EXPECT_EQ(MatchFeatures(a, Frame({Feature(160, 100, 0)}), o).size(), 1u) << "60 px: inside";
  EXPECT_TRUE(MatchFeatures(a, Frame({Feature(160.5, 100, 0)}), o).empty()) << "60.5 px";
  // A far identical descriptor neither matches nor spoils the ratio test of a near one.
  const auto near = MatchFeatures(a, Frame({Feature(300, 100, 0), Feature(105, 100, 10)}), o);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].to, 1);
}

TEST(MatchFeatures, OnlyStereoFeaturesTakePart) {
  const StereoFrame a = Frame({Feature(100, 100, 0, false), Feature(200, 100, 100)});
  const StereoFrame b = Frame({Feature(100, 100, 0), Feature(200, 100, 100, false)});
  EXPECT_TRUE(MatchFeatures(a, b, {}).empty());
}

TEST(MatchFeatures, MatchesMustBeMutual) {
  // a0's best in b is b0 (10 bits), but b0's best in a is a1 (2 bits): no pair for a0; a1-b0
  // is mutual.
  const StereoFrame a = Frame({Feature(100, 100, 0), Feature(110, 100, 12)});
  const StereoFrame b = Frame({Feature(105, 100, 10), Feature(300, 100, 0)});
  DescriptorMatchOptions o;
  o.ratio = 1.0;
  const auto m = MatchFeatures(a, b, o);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].from, 1);
  EXPECT_EQ(m[0].to, 0);
}

TEST(MatchFeatures, TheGridFindsWhatTheWholeSearchFinds) {
  // A lattice of features (every third mono) with few descriptor values, so that ties and
  // ratio rejections are common; the second frame shifted by flows up to the gate. The frames
  // searched through their grids must give the matches of the frames searched whole.
  std::vector<FrameFeature> from_features, to_features;
  for (int k = 0; k < 400; ++k) {
    const double u = 20 + (k * 37) % 620, v = 15 + (k * 53) % 340;
    from_features.push_back(Feature(u, v, (k * 7) % 23, k % 3 != 0));
    to_features.push_back(Feature(u + (k % 11) * 5 - 25, v + (k % 7) * 6 - 18, (k * 5) % 23));
  }
  StereoFrame from = Frame(from_features), to = Frame(to_features);
  DescriptorMatchOptions o;
  o.max_flow_px = 40;
  o.ratio = 0.95;
  const std::vector<FeatureMatch> whole = MatchFeatures(from, to, o);
  from.grid = FeatureGrid(from.features, 672, 376, 16);
  to.grid = FeatureGrid(to.features, 672, 376, 16);
  const std::vector<FeatureMatch> gridded = MatchFeatures(from, to, o);
  ASSERT_GT(whole.size(), 20u) << "the case must hold matches";
  ASSERT_EQ(gridded.size(), whole.size());
  for (size_t m = 0; m < whole.size(); ++m) {
    EXPECT_EQ(gridded[m].from, whole[m].from) << m;
    EXPECT_EQ(gridded[m].to, whole[m].to) << m;
  }
}

TEST(MatchFeatures, InvalidOptionsThrow) {
  const StereoFrame a = Frame({Feature(100, 100, 0)});
  for (auto set : {+[](DescriptorMatchOptions& o) { o.max_hamming = -1; },
                   +[](DescriptorMatchOptions& o) { o.ratio = 0; },
                   +[](DescriptorMatchOptions& o) { o.ratio = 1.5; },
                   +[](DescriptorMatchOptions& o) { o.max_flow_px = 0; }}) {
    DescriptorMatchOptions o;
    set(o);
    EXPECT_FALSE(o.Check().empty());
    EXPECT_THROW(MatchFeatures(a, a, o), std::invalid_argument);
  }
}

}  // namespace
}  // namespace mmvo

namespace mmvo {
namespace {

// A stereo feature at pixel (u, v) with its point at depth z seen by `rig`'s left camera.
FrameFeature PointFeature(const StereoRig& rig, double u, double v, double z, int bits) {
  FrameFeature f;
  f.pixel = Vec2(u, v);
  f.point_cam = rig.left.Unproject(f.pixel, z);
  f.u_right = u - rig.Disparity(z);
  f.sigma_z_m = 0.01;
  f.descriptor = Bits(bits);
  return f;
}

TEST(MatchFeaturesGuided, FindsWhatThePredictionMovedBeyondTheFlowGate) {
  // A turn moves the features more than the 60 px flow gate; the prediction puts them where
  // they are.
  StereoRig rig;
  const Pose3 turn =
      MakePose(Eigen::AngleAxisd(0.2, Vec3::UnitY()).toRotationMatrix(), Vec3::Zero());
  StereoFrame from, to;
  from.features = {PointFeature(rig, 200, 150, 4, 0), PointFeature(rig, 400, 250, 5, 100)};
  for (const FrameFeature& f : from.features) {
    const Vec3 moved = turn * f.point_cam;
    const Vec2 pixel = rig.left.Project(moved);
    to.features.push_back(PointFeature(rig, pixel.x(), pixel.y(), moved.z(), 0));
    to.features.back().descriptor = f.descriptor;
  }
  ASSERT_GT((to.features[0].pixel - from.features[0].pixel).norm(), 60);
  to.grid = FeatureGrid(to.features, rig.left.width, rig.left.height, 16);
  EXPECT_TRUE(MatchFeatures(from, to, {}).empty()) << "beyond the flow gate";
  const std::vector<FeatureMatch> m = MatchFeaturesGuided(from, to, rig, turn, {}, {});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].from, 0);
  EXPECT_EQ(m[0].to, 0);
  EXPECT_EQ(m[1].from, 1);
  EXPECT_EQ(m[1].to, 1);
}

TEST(MatchFeaturesGuided, AFeatureThePredictionMissesIsMatchedWithinTheFlowGate) {
  // No motion predicted, but the second feature moved 30 px (a mover): found by the flow gate.
  StereoRig rig;
  StereoFrame from, to;
  from.features = {PointFeature(rig, 200, 150, 4, 0), PointFeature(rig, 400, 250, 5, 100)};
  to.features = {PointFeature(rig, 200, 150, 4, 0), PointFeature(rig, 430, 250, 5, 100)};
  to.grid = FeatureGrid(to.features, rig.left.width, rig.left.height, 16);
  const std::vector<FeatureMatch> m = MatchFeaturesGuided(from, to, rig, Pose3::Identity(), {}, {});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1].from, 1);
  EXPECT_EQ(m[1].to, 1);
}

TEST(MatchFeatures, MasksLeaveFeaturesOut) {
  const StereoFrame a = Frame({Feature(100, 100, 0), Feature(200, 100, 100)});
  const StereoFrame b = Frame({Feature(101, 100, 0), Feature(201, 100, 100)});
  const std::vector<uint8_t> first_only = {1, 0};
  const auto m = MatchFeatures(a, b, {}, &first_only, nullptr);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].from, 0);
  const std::vector<uint8_t> wrong_size = {1};
  EXPECT_THROW(MatchFeatures(a, b, {}, nullptr, &wrong_size), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
