// Motions on the floor, with analytic answers.
#include "mmvo/conversion/floor_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmvo {
namespace {

constexpr double kDeg = M_PI / 180;

// A body frame tilted by `tilt` (so that its axes are not the world's) standing at `position`.
Pose3 Body(double yaw, const Vec3& position, const Vec3& up, const Mat3& tilt) {
  return MakePose(Mat3(AxisAngle(up, yaw) * tilt), position);
}

TEST(FloorMotion, AMotionOnTheFloorIsKept) {
  const Vec3 up(0, 0, 1);
  const Mat3 tilt = AxisAngle(Vec3(1, 2, 0).normalized(), 20 * kDeg);
  const Pose3 start = Body(0.3, Vec3(1, 2, 0.4), up, tilt);
  for (double yaw : {-2.5, 0.0, 0.7, 3.0}) {
    const Pose3 moved = Body(0.3 + yaw, Vec3(-3, 5, 0.4), up, tilt);
    EXPECT_NEAR(TiltChange(moved, start, up), 0, 1e-12) << yaw;
    const Pose3 on_floor = OnFloor(moved, start, up);
    EXPECT_TRUE(on_floor.isApprox(moved, 1e-12)) << yaw;
  }
}

TEST(FloorMotion, TiltAndHeightChangesAreDropped) {
  // Up along -y, as in an optical frame: the answer does not depend on the world's axes.
  const Vec3 up(0, -1, 0);
  const Pose3 start = Body(0.2, Vec3(0.5, -0.3, 4), up, Mat3::Identity());
  const Pose3 truth = Body(0.2 + 1.1, Vec3(1.5, -0.3, 6), up, Mat3::Identity());
  // The estimate pitched by 4 degrees about a horizontal axis and 3 cm high.
  Pose3 estimate = truth;
  estimate.linear() = AxisAngle(Vec3(1, 0, 0), 4 * kDeg) * truth.linear();
  estimate.translation() += 0.03 * up + Vec3(0.01, 0, 0);
  EXPECT_NEAR(TiltChange(estimate, start, up), 4 * kDeg, 1e-12);
  const Pose3 on_floor = OnFloor(estimate, start, up);
  // The turn about up is the truth's to first order in the tilt (1 - cos terms: 1e-3 rad here).
  EXPECT_LT(RotationAngle(on_floor.linear().transpose() * truth.linear()), 2e-3);
  EXPECT_NEAR(TiltChange(on_floor, start, up), 0, 1e-12);
  // The height is the start's, the position along the floor the estimate's.
  EXPECT_TRUE(on_floor.translation().isApprox(truth.translation() + Vec3(0.01, 0, 0), 1e-12));
}

TEST(FloorMotion, APureTiltHasNoTurn) {
  const Vec3 up(0, 0, 1);
  const Pose3 start = Body(0.4, Vec3::Zero(), up, Mat3::Identity());
  Pose3 moved = start;
  moved.linear() = AxisAngle(Vec3(0, 1, 0), 30 * kDeg) * start.linear();
  EXPECT_NEAR(TiltChange(moved, start, up), 30 * kDeg, 1e-12);
  EXPECT_TRUE(OnFloor(moved, start, up).isApprox(start, 1e-12));
}

}  // namespace
}  // namespace mmvo
