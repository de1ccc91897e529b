#include "mmvo/geometry/pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmvo {
namespace {

TEST(Pose, NamingRuleComposes) {
  const Pose3 world_from_base = PlanarPose(1.0, 2.0, 0.0, M_PI / 2);
  const Pose3 base_from_cam = MakePose(Mat3::Identity(), Vec3(0.5, 0, 1.0));
  const Pose3 world_from_cam = world_from_base * base_from_cam;
  // The camera is 0.5 m ahead of a base that faces +y.
  EXPECT_NEAR((world_from_cam.translation() - Vec3(1.0, 2.5, 1.0)).norm(), 0.0, 1e-12);
}

TEST(Pose, OpticalAxesOfALevelCamera) {
  const Mat3 base_from_optical = BaseFromOpticalRotation(0.0);
  EXPECT_NEAR((base_from_optical * Vec3::UnitZ() - Vec3::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((base_from_optical * Vec3::UnitX() + Vec3::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR(base_from_optical.determinant(), 1.0, 1e-12);
}

TEST(Pose, PitchDownTiltsTheViewTowardTheFloor) {
  const Vec3 view = BaseFromOpticalRotation(0.2) * Vec3::UnitZ();
  EXPECT_NEAR(view.z(), -std::sin(0.2), 1e-12);
  EXPECT_GT(view.x(), 0.9);
}

TEST(Pose, InterpolateEndsAndMiddle) {
  const Pose3 a = PlanarPose(0, 0, 0, 0);
  const Pose3 b = PlanarPose(2, 0, 0, 1.0);
  EXPECT_TRUE(Interpolate(a, b, 0).isApprox(a));
  EXPECT_TRUE(Interpolate(a, b, 1).isApprox(b));
  const Pose3 mid = Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(RotationAngle(mid.linear()), 0.5, 1e-9);
}

}  // namespace
}  // namespace mmvo
