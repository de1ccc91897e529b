#include "mmvo/frontend/stereo_matcher.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mmvo/frontend/synthetic_image.h"

namespace mmvo {
namespace {

struct Outcome {
  size_t features = 0, matches = 0;
  double mean_abs_error = 0, worst = 0;
};

Outcome Match(double disparity) {
  Image8 left, right;
  testing::StereoPair(672, 376, disparity, 1.0, left, right);
  const DetectionResult detected = DetectFeatures(left);
  const StereoRig rig;
  const auto matches = MatchStereo(left, right, detected.features, rig);
  Outcome o;
  o.features = detected.features.size();
  o.matches = matches.size();
  for (const StereoMatch& m : matches) {
    const double error = std::abs(m.disparity - disparity);
    o.mean_abs_error += error / matches.size();
    o.worst = std::max(o.worst, error);
    EXPECT_NEAR(m.point.point_cam.z(), rig.left.fx * rig.baseline_m / m.disparity, 1e-9);
  }
  return o;
}

// The cost minimum lands on the true whole-pixel disparity; the equiangular sub-pixel fit
// then moves a match by at most a tenth of a pixel where the two neighbouring costs differ
// (the parabola fit moved it less here, but locks sub-pixel disparities towards whole pixels
// on rendered images, see docs/odometry.md).
TEST(StereoMatcher, IntegerDisparityIsFoundWithinATenth) {
  const Outcome o = Match(17.0);
  EXPECT_GT(o.matches, o.features * 8 / 10) << o.matches << " of " << o.features;
  EXPECT_LT(o.mean_abs_error, 0.02);
  EXPECT_LT(o.worst, 0.1);
}

TEST(StereoMatcher, FractionalDisparityWithinATenthOfAPixel) {
  const Outcome o = Match(12.4);
  EXPECT_GT(o.matches, o.features * 7 / 10) << o.matches << " of " << o.features;
  EXPECT_LT(o.mean_abs_error, 0.1);
  EXPECT_LT(o.worst, 1.0) << "the left-right check removes gross errors";
}

TEST(StereoMatcher, BadOptionsAreRejected) {
  StereoMatchOptions o;
  o.max_disparity_px = 0;
  EXPECT_NE(o.Check(), "");
}

}  // namespace
}  // namespace mmvo
