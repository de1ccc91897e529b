#include "mmvo/frontend/projection_matcher.h"

#include <gtest/gtest.h>

#include "mmvo/frontend/synthetic_image.h"

namespace mmvo {
namespace {

// Two views of the lattice texture, the second moved 7 px left; the right image of each pair
// is a 10 px disparity copy, so every stereo feature has u_right = u - 10.
struct Views {
  StereoFrame first, second;
};

Views MakeViews() {
  Image8 left0, right0, left1, right1;
  testing::StereoPair(672, 376, 10.0, 1.0, left0, right0);
  Image8 unused;
  testing::StereoPair(672, 376, 7.0, 1.0, unused, left1);  // left1(x) = left0(x + 7)
  testing::StereoPair(672, 376, 17.0, 1.0, unused, right1);
  StereoRig rig;
  StereoFrontend frontend(rig, {});
  return {frontend.Process(left0, right0, 0, 0.0), frontend.Process(left1, right1, 1, 0.1)};
}

std::vector<ProjectedPoint> Predict(const StereoFrame& from, Vec2 shift) {
  std::vector<ProjectedPoint> points;
  for (const FrameFeature& f : from.features) {
    points.push_back({f.pixel + shift, f.HasStereo() ? f.u_right + shift.x() : -1, f.descriptor});
  }
  return points;
}

TEST(ProjectionMatcher, GoodPredictionFindsTheMovedFeature) {
  const Views v = MakeViews();
  ASSERT_GT(v.first.StereoCount(), 300);
  const auto points = Predict(v.first, Vec2(-7 + 2.0, 1.0));  // prediction off by (2, 1) px
  const std::vector<int> match = MatchByProjection(v.second, points, {});
  int matched = 0, wrong = 0;
  for (size_t p = 0; p < points.size(); ++p) {
    if (match[p] < 0) continue;
    ++matched;
    const Vec2 expected = v.first.features[p].pixel + Vec2(-7, 0);
    if ((v.second.features[match[p]].pixel - expected).norm() > 1e-9) ++wrong;
  }
  EXPECT_GT(matched, int(points.size()) * 7 / 10) << matched << " of " << points.size();
  EXPECT_EQ(wrong, 0);
}

TEST(ProjectionMatcher, PredictionOutsideTheWindowMatchesNothingRight) {
  const Views v = MakeViews();
  ProjectionMatchOptions options;
  options.radius_px = 3;
  const auto points = Predict(v.first, Vec2(-7 + 30.0, 0.0));
  const std::vector<int> match = MatchByProjection(v.second, points, options);
  int right = 0;
  for (size_t p = 0; p < points.size(); ++p) {
    if (match[p] < 0) continue;
    const Vec2 expected = v.first.features[p].pixel + Vec2(-7, 0);
    if ((v.second.features[match[p]].pixel - expected).norm() < 1e-9) ++right;
  }
  EXPECT_EQ(right, 0);
}

TEST(ProjectionMatcher, EachFeatureGoesToOnePoint) {
  const Views v = MakeViews();
  auto points = Predict(v.first, Vec2(-7, 0));
  points.push_back(points.front());  // a duplicate competing for the same feature
  const std::vector<int> match = MatchByProjection(v.second, points, {});
  std::vector<int> claims(v.second.features.size(), 0);
  for (int m : match) {
    if (m >= 0) ++claims[m];
  }
  for (int c : claims) EXPECT_LE(c, 1);
}

TEST(ProjectionMatcher, BadOptionsAreRejected) {
  ProjectionMatchOptions o;
  o.ratio = 0;
  EXPECT_NE(o.Check(), "");
  EXPECT_THROW(MatchByProjection(StereoFrame{}, {}, o), std::invalid_argument);
}

TEST(FeatureGrid, QueryReturnsExactlyTheWindow) {
  std::vector<FrameFeature> features(3);
  features[0].pixel = Vec2(10, 10), features[1].pixel = Vec2(25, 12),
  features[2].pixel = Vec2(50, 50);
  const FeatureGrid grid(features, 100, 100, 16);
  std::vector<int> found;
  grid.Query(Vec2(18, 11), 8, features, &found);
  EXPECT_EQ(found, (std::vector<int>{0, 1}));
  grid.Query(Vec2(18, 11), 6, features, &found);
  EXPECT_TRUE(found.empty());
}

}  // namespace
}  // namespace mmvo
