// The synthetic correspondence sets: what they hold, and the options they refuse.
#include "mmvo/segmentation/synthetic_correspondences.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mmvo {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

SyntheticSegmentationOptions OneMotion() {
  SyntheticSegmentationOptions o;
  o.motions = {{30, Vec3(0, 0, 4), 1.0, Vec3(0.1, 0, 0), Vec3(0, 0.1, 0)}};
  return o;
}

TEST(SyntheticCorrespondences, NoiseFreePointsFollowTheirMotionAndOutliersAreAdded) {
  SyntheticSegmentationOptions o = OneMotion();
  o.sigma_at_1m = 0;
  o.lateral_sigma_at_1m = 0;
  o.outlier_share = 0.1;
  const SyntheticSegmentationCase c = MakeSyntheticCase(o);
  ASSERT_EQ(c.correspondences.size(), 33u);  // 30 inliers + round(0.1 * 30) outliers
  ASSERT_EQ(c.motions.size(), 1u);
  for (int k = 0; k < 30; ++k) {
    EXPECT_EQ(c.labels[k], 0);
    EXPECT_LT((c.motions[0] * c.correspondences[k].from - c.correspondences[k].to).norm(), 1e-12);
  }
  for (int k = 30; k < 33; ++k) EXPECT_EQ(c.labels[k], Segmentation::kOutlier);
}

// Every class of invalid field is named by Check() and refused by MakeSyntheticCase.
TEST(SyntheticCorrespondences, InvalidOptionsAreRejectedWithTheField) {
  EXPECT_EQ(OneMotion().Check(), "");
  auto rejected = [](const SyntheticSegmentationOptions& o, const std::string& field) {
    EXPECT_NE(o.Check().find(field), std::string::npos) << o.Check();
    try {
      MakeSyntheticCase(o);
      ADD_FAILURE() << "no error for bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "synthetic segmentation options: " + o.Check());
    }
  };
  rejected(SyntheticSegmentationOptions{}, "motions must not be empty");
  SyntheticSegmentationOptions o = OneMotion();
  o.motions.push_back(o.motions[0]);
  o.motions[1].points = 0;
  rejected(o, "motions[1]: points");
  for (double bad : {0.0, -1.0, kNan, kInf}) {
    o = OneMotion(), o.motions[0].extent_m = bad;
    rejected(o, "motions[0]: extent_m");
  }
  o = OneMotion(), o.motions[0].centre.x() = kNan;
  rejected(o, "motions[0]: centre");
  o = OneMotion(), o.motions[0].translation.y() = kInf;
  rejected(o, "motions[0]: translation");
  o = OneMotion(), o.motions[0].rotation_axis_angle.z() = kNan;
  rejected(o, "rotation_axis_angle");
  for (double bad : {-0.1, 1.5, kNan}) {
    o = OneMotion(), o.outlier_share = bad;
    rejected(o, "outlier_share");
  }
  for (double bad : {-0.001, kNan, kInf}) {
    o = OneMotion(), o.sigma_at_1m = bad;
    rejected(o, "sigma_at_1m");
  }
  for (double bad : {kNan, -kInf}) {
    o = OneMotion(), o.lateral_sigma_at_1m = bad;
    rejected(o, "lateral_sigma_at_1m");
  }
  o = OneMotion(), o.lateral_sigma_at_1m = -1;  // negative: isotropic, valid
  EXPECT_EQ(o.Check(), "");
}

}  // namespace
}  // namespace mmvo
