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

// The angle of a rotation against the angle it was made with, from tiny (per-frame RPE) to a
// half turn: relative error at most 1e-12 throughout (acos of the trace gave 0 at 1e-8 rad and
// a relative error of about 1e-8 at 0.013 deg).
TEST(Pose, RotationAngleIsExactFromZeroToPi) {
  const Vec3 axes[] = {Vec3::UnitX(), Vec3::UnitZ(), Vec3(1, -2, 0.5).normalized(),
                       Vec3(-0.3, 0.4, 0.866).normalized()};
  for (double angle :
       {1e-12, 1e-8, 1e-4, 0.013 * M_PI / 180, 1.0, M_PI / 2, M_PI - 1e-3, M_PI - 1e-6, M_PI}) {
    for (const Vec3& axis : axes) {
      const double got = RotationAngle(AxisAngle(axis, angle));
      EXPECT_LE(std::abs(got - angle), 1e-12 * angle)
          << "angle " << angle << " about " << axis.transpose() << ": got " << got;
    }
  }
  EXPECT_EQ(RotationAngle(Mat3::Identity()), 0.0);
  // Exactly a half turn (R symmetric, its skew-symmetric part zero): atan2(0, -1) = pi.
  EXPECT_EQ(RotationAngle(Eigen::Vector3d(1, -1, -1).asDiagonal()), M_PI);
  EXPECT_EQ(RotationAngle(Eigen::Vector3d(-1, -1, 1).asDiagonal()), M_PI);
  // The angle is that of the rotation either way round.
  const Mat3 r = AxisAngle(Vec3(0.2, 0.3, -0.9), 0.7);
  EXPECT_NEAR(RotationAngle(r.transpose()), 0.7, 1e-15);
}

}  // namespace
}  // namespace mmvo
