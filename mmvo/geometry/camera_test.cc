#include "mmvo/geometry/camera.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

TEST(PinholeCamera, ProjectionRoundTrip) {
  PinholeCamera camera;
  for (double u : {0.5, 100.25, 671.5}) {
    for (double v : {0.5, 187.0, 375.5}) {
      for (double z : {0.3, 2.0, 25.0}) {
        const Vec2 back = camera.Project(camera.Unproject(Vec2(u, v), z));
        EXPECT_NEAR(back.x(), u, 1e-9);
        EXPECT_NEAR(back.y(), v, 1e-9);
      }
    }
  }
}

TEST(PinholeCamera, CheckRejectsBadIntrinsics) {
  PinholeCamera camera;
  EXPECT_EQ(camera.Check(), "");
  camera.fx = 0;
  EXPECT_NE(camera.Check(), "");
}

TEST(StereoRig, DisparityAndRightCameraOffset) {
  StereoRig rig;
  EXPECT_NEAR(rig.Disparity(2.0), 350.0 * 0.12 / 2.0, 1e-12);
  // A point straight ahead of the right camera projects at cx in the right image and at
  // cx + disparity in the left image.
  const Vec3 point_right(0, 0, 2.0);
  const Vec3 point_left = rig.LeftFromRight() * point_right;
  EXPECT_NEAR(rig.left.Project(point_left).x() - rig.left.cx, rig.Disparity(2.0), 1e-9);
}

}  // namespace
}  // namespace mmvo
