#include "mmvo/geometry/stereo.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

TEST(Stereo, TriangulationInvertsProjection) {
  StereoRig rig;
  const Vec3 point(0.4, -0.2, 3.0);
  const Vec2 left = rig.left.Project(point);
  const Vec2 right = rig.left.Project(rig.LeftFromRight().inverse() * point);
  const StereoPoint p = Triangulate(rig, left, left.x() - right.x(), 0.1);
  EXPECT_NEAR((p.point_cam - point).norm(), 0, 1e-9);
  // sigma_z = z^2 / (fx b) sigma_d: 9 / 42 * 0.1.
  EXPECT_NEAR(p.sigma_z_m, 9.0 / 42.0 * 0.1, 1e-12);
}

TEST(Stereo, NonPositiveDisparityIsRejected) {
  EXPECT_THROW(Triangulate(StereoRig{}, Vec2(1, 1), 0.0, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
