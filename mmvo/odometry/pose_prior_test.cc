// The pose prior: its residuals and Jacobian, and its pull in motion-only bundle adjustment.
#include "mmvo/odometry/pose_prior.h"

#include <gtest/gtest.h>

#include "mmvo/odometry/bundle_adjustment.h"

namespace mmvo {
namespace {

PosePrior Prior(const Pose3& cam_from_ref, double rotation_sigma, double position_sigma) {
  PosePrior prior;
  prior.cam_from_ref = cam_from_ref;
  prior.pivot_ref = Vec3(0.3, -0.2, 4.0);
  prior.rotation_sigma_rad = rotation_sigma;
  prior.position_sigma_m = position_sigma;
  return prior;
}

Eigen::Matrix<double, 6, 1> Residual(const PosePriorCost& cost, const PoseParameters& pose) {
  Eigen::Matrix<double, 6, 1> r;
  const double* parameters[1] = {pose.data()};
  cost.Evaluate(parameters, r.data(), nullptr);
  return r;
}

TEST(PosePrior, ResidualsAreTheTurnAndThePivotsShiftOverTheirSigmas) {
  const Pose3 expected = MakePose(AxisAngle(Vec3(0, 1, 0), 0.2), Vec3(0.1, 0, -0.5));
  const PosePriorCost cost(Prior(expected, 0.01, 0.02));
  EXPECT_LT(Residual(cost, ToParameters(expected)).norm(), 1e-12);
  // Turned by 0.005 rad about the pivot (as seen from the camera): rotation residual 0.5
  // sigma, no shift of the pivot.
  const Vec3 pivot_cam = expected * Vec3(0.3, -0.2, 4.0);
  const Pose3 turn = MakePose(AxisAngle(Vec3(0, 1, 0), 0.005), Vec3::Zero());
  const Pose3 about_pivot = Pose3(Eigen::Translation3d(pivot_cam)) * turn *
                            Pose3(Eigen::Translation3d(-pivot_cam)) * expected;
  const Eigen::Matrix<double, 6, 1> r = Residual(cost, ToParameters(about_pivot));
  EXPECT_NEAR(r[1], 0.5, 1e-9);
  EXPECT_LT(r.tail<3>().norm(), 1e-9);
}

// On the floor: up is the camera's -y (a level camera); the turn about up and the slide along
// the floor are free, the tilt and the height are not.
PosePrior FloorPrior(const Pose3& cam_from_ref) {
  PosePrior prior = Prior(cam_from_ref, 0, 0);
  prior.up_cam = Vec3(0, -2, 0);  // any length: only its direction counts
  prior.tilt_sigma_rad = 0.01;
  prior.height_sigma_m = 0.02;
  return prior;
}

// `expected` moved by `motion` about the pivot, as seen from the camera.
Pose3 AboutPivot(const Pose3& expected, const Pose3& motion) {
  const Vec3 pivot_cam = expected * Vec3(0.3, -0.2, 4.0);
  return Pose3(Eigen::Translation3d(pivot_cam)) * motion * Pose3(Eigen::Translation3d(-pivot_cam)) *
         expected;
}

TEST(PosePrior, OnTheFloorTheTurnAndTheSlideAreFreeAndTheTiltAndHeightAreNot) {
  const Pose3 expected = MakePose(AxisAngle(Vec3(0, 1, 0), 0.2), Vec3(0.1, 0, -0.5));
  const PosePriorCost cost(FloorPrior(expected));
  // A turn of 0.3 rad about up and a slide of 0.5 m along the floor cost nothing.
  const Pose3 on_floor = MakePose(AxisAngle(Vec3(0, 1, 0), 0.3), Vec3(0.4, 0, -0.3));
  EXPECT_LT(Residual(cost, ToParameters(AboutPivot(expected, on_floor))).norm(), 1e-9);
  // A tilt of 0.005 rad about the camera's x: half a sigma; a rise of 0.01 m: half a sigma.
  const Eigen::Matrix<double, 6, 1> tilted = Residual(
      cost,
      ToParameters(AboutPivot(expected, MakePose(AxisAngle(Vec3(1, 0, 0), 0.005), Vec3::Zero()))));
  EXPECT_NEAR(tilted[0], 0.5, 1e-9);
  EXPECT_LT(tilted.tail<3>().norm(), 1e-9);
  const Eigen::Matrix<double, 6, 1> risen = Residual(
      cost, ToParameters(AboutPivot(expected, MakePose(Mat3::Identity(), Vec3(0, -0.01, 0)))));
  EXPECT_NEAR(risen[4], -0.5, 1e-9);
  EXPECT_NEAR(risen.norm(), 0.5, 1e-9);
}

class PosePriorJacobian : public ::testing::TestWithParam<bool> {};

TEST_P(PosePriorJacobian, MatchesNumericDifferences) {
  const Pose3 expected = MakePose(AxisAngle(Vec3(0, 1, 0), 0.2), Vec3(0.1, 0, -0.5));
  PosePrior prior = Prior(expected, 0.01, 0.02);
  if (GetParam()) {  // the floor's axes, with the turn and the slide given sigmas too
    prior.up_cam = Vec3(0.1, -1, 0.2).normalized();
    prior.tilt_sigma_rad = 0.003;
    prior.height_sigma_m = 0.005;
  }
  const PosePriorCost cost(prior);
  const Pose3 at = MakePose(AxisAngle(Vec3(1, 2, 3).normalized(), 0.21), Vec3(0.12, 0.01, -0.48));
  const PoseParameters x = ToParameters(at);
  Eigen::Matrix<double, 6, 7, Eigen::RowMajor> J;
  Eigen::Matrix<double, 6, 1> r;
  const double* parameters[1] = {x.data()};
  double* jacobians[1] = {J.data()};
  cost.Evaluate(parameters, r.data(), jacobians);
  const PoseManifold manifold;
  const double h = 1e-7;
  for (int k = 0; k < 6; ++k) {
    double delta[6] = {0, 0, 0, 0, 0, 0};
    delta[k] = h;
    PoseParameters moved;
    manifold.Plus(x.data(), delta, moved.data());
    const Eigen::Matrix<double, 6, 1> numeric = (Residual(cost, moved) - r) / h;
    EXPECT_LT((numeric - J.col(k)).norm(), 1e-5 * std::max(1.0, numeric.norm())) << "column " << k;
  }
  EXPECT_EQ(J.col(6).norm(), 0) << "the quaternion's extra column";
}

INSTANTIATE_TEST_SUITE_P(IsotropicAndOnTheFloor, PosePriorJacobian, ::testing::Bool());

TEST(PosePrior, PullsAWeaklyObservedPose) {
  const StereoRig rig;
  const Pose3 truth = MakePose(Mat3::Identity(), Vec3::Zero());
  std::vector<PoseObservation> observations;
  for (int i = 0; i < 20; ++i) {
    const Vec3 p(-1 + 0.1 * i, 0.3 * (i % 3) - 0.3, 6 + 0.05 * (i % 4));
    const Vec3 c = truth * p;
    const Vec2 pixel = rig.left.Project(c);
    observations.push_back({p, {pixel, pixel.x() - rig.Disparity(c.z())}});
  }
  const Pose3 expected = MakePose(AxisAngle(Vec3(0, 1, 0), 0.01), Vec3(0.01, 0, 0));
  for (double sigma_scale : {1e-4, 1e4}) {
    Pose3 estimate = truth;
    const PosePrior prior = Prior(expected, 0.01 * sigma_scale, 0.01 * sigma_scale);
    OptimizePose(rig, observations, {}, &estimate, &prior);
    const double to_prior = RotationAngle(estimate.linear().transpose() * expected.linear());
    const double to_truth = RotationAngle(estimate.linear());
    if (sigma_scale < 1) {
      EXPECT_LT(to_prior, 1e-3) << "a tight prior holds the pose";
    } else {
      EXPECT_LT(to_truth, 1e-4) << "a loose prior leaves it to the points";
    }
  }
}

}  // namespace
}  // namespace mmvo
