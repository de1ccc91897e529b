#include "mmvo/odometry/reprojection_error.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>

namespace mmvo {
namespace {

Pose3 SomePose() {
  Pose3 pose = Pose3::Identity();
  pose.linear() = (Eigen::AngleAxisd(0.2, Vec3::UnitY()) * Eigen::AngleAxisd(-0.1, Vec3::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Vec3(0.3, -0.1, 0.5);
  return pose;
}

TEST(ReprojectionError, ZeroAtTheTrueProjection) {
  const StereoRig rig;
  const Pose3 cam_from_ref = SomePose();
  const Vec3 point_ref(0.4, 0.2, 3.0);
  const Vec3 p = cam_from_ref * point_ref;
  const Vec2 pixel = rig.left.Project(p);
  const Measurement m{pixel, pixel.x() - rig.Disparity(p.z())};
  EXPECT_NEAR(ObservationChi2(rig, m, 1.0, cam_from_ref, point_ref), 0.0, 1e-18);
  // One pixel off in u and u_right, sigma 0.5: chi2 = 2^2 + 2^2.
  const Measurement off{pixel + Vec2(1, 0), m.u_right + 1};
  EXPECT_NEAR(ObservationChi2(rig, off, 0.5, cam_from_ref, point_ref), 8.0, 1e-9);
  EXPECT_TRUE(std::isinf(ObservationChi2(rig, m, 1.0, cam_from_ref, Vec3(0, 0, -5))));
}

TEST(ReprojectionError, ParametersRoundTrip) {
  const Pose3 pose = SomePose();
  EXPECT_TRUE(FromParameters(ToParameters(pose)).isApprox(pose, 1e-12));
  EXPECT_TRUE(FromParameters(ToParameters(Pose3::Identity())).isApprox(Pose3::Identity()));
}

// The analytic Jacobians against central differences, taken through PoseManifold::Plus for
// the pose (so in the tangent space the solver steps in) and directly for the point.
// (ceres::GradientChecker differentiates the ambient quaternion instead, which the [I6; 0]
// PlusJacobian of PoseManifold does not describe.)
template <int N>
void CheckJacobians() {
  const StereoRig rig;
  const Measurement m{Vec2(300.2, 150.7), N == 3 ? 280.1 : -1.0};
  const ReprojectionCost<N> cost(rig, m, 0.8);
  const PoseManifold manifold;
  const PoseParameters pose = ToParameters(SomePose());
  const Vec3 point(0.4, 0.2, 3.0);
  double pose_jacobian[N * 7], point_jacobian[N * 3], residual[N];
  const double* at[2] = {pose.data(), point.data()};
  double* jacobians[2] = {pose_jacobian, point_jacobian};
  ASSERT_TRUE(cost.Evaluate(at, residual, jacobians));
  auto residual_at = [&](const PoseParameters& p, const Vec3& x) {
    Eigen::Matrix<double, N, 1> r;
    const double* parameters[2] = {p.data(), x.data()};
    EXPECT_TRUE(cost.Evaluate(parameters, r.data(), nullptr));
    return r;
  };
  const double h = 1e-6;
  double worst = 0;
  for (int k = 0; k < 6; ++k) {
    double step[6] = {0, 0, 0, 0, 0, 0};
    PoseParameters plus, minus;
    step[k] = h;
    manifold.Plus(pose.data(), step, plus.data());
    step[k] = -h;
    manifold.Plus(pose.data(), step, minus.data());
    // A matrix, not auto: an Eigen expression would keep references to the temporaries.
    const Eigen::Matrix<double, N, 1> numeric =
        (residual_at(plus, point) - residual_at(minus, point)) / (2 * h);
    for (int i = 0; i < N; ++i) {
      const double analytic = pose_jacobian[i * 7 + k];
      worst =
          std::max(worst, std::abs(analytic - numeric[i]) / std::max(1.0, std::abs(numeric[i])));
    }
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3 offset = Vec3::Unit(k) * h;
    // A matrix, not auto: an Eigen expression would keep references to the temporaries.
    const Eigen::Matrix<double, N, 1> numeric =
        (residual_at(pose, point + offset) - residual_at(pose, point - offset)) / (2 * h);
    for (int i = 0; i < N; ++i) {
      const double analytic = point_jacobian[i * 3 + k];
      worst =
          std::max(worst, std::abs(analytic - numeric[i]) / std::max(1.0, std::abs(numeric[i])));
    }
  }
  EXPECT_LT(worst, 1e-5) << "largest relative Jacobian error";
  for (int i = 0; i < N; ++i) EXPECT_EQ(pose_jacobian[i * 7 + 6], 0.0) << "unused 7th column";
}

// PoseOnlyCost is the same residual with the point held fixed.
TEST(ReprojectionError, PoseOnlyCostMatchesTheFullCost) {
  const StereoRig rig;
  const Measurement m{Vec2(300.2, 150.7), 280.1};
  const Vec3 point(0.4, 0.2, 3.0);
  PoseParameters pose = ToParameters(SomePose());
  const ReprojectionCost<3> full(rig, m, 0.8);
  const PoseOnlyCost<3> pose_only(rig, m, 0.8, point);
  double r_full[3], r_pose[3], j_full_pose[21], j_full_point[9], j_pose[21];
  const double* both[2] = {pose.data(), point.data()};
  double* full_jacobians[2] = {j_full_pose, j_full_point};
  const double* one[1] = {pose.data()};
  double* pose_jacobians[1] = {j_pose};
  ASSERT_TRUE(full.Evaluate(both, r_full, full_jacobians));
  ASSERT_TRUE(pose_only.Evaluate(one, r_pose, pose_jacobians));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r_full[i], r_pose[i]);
  for (int i = 0; i < 21; ++i) EXPECT_EQ(j_full_pose[i], j_pose[i]);
}

TEST(PoseManifold, PlusThenMinusGivesTheStepBack) {
  const PoseManifold manifold;
  const PoseParameters x = ToParameters(SomePose());
  const double delta[6] = {0.01, -0.02, 0.03, 0.002, -0.001, 0.003};
  PoseParameters y;
  ASSERT_TRUE(manifold.Plus(x.data(), delta, y.data()));
  double back[6];
  ASSERT_TRUE(manifold.Minus(y.data(), x.data(), back));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(back[i], delta[i], 1e-12) << i;
}

TEST(ReprojectionError, StereoJacobiansMatchNumericDifferences) { CheckJacobians<3>(); }
TEST(ReprojectionError, MonoJacobiansMatchNumericDifferences) { CheckJacobians<2>(); }

}  // namespace
}  // namespace mmvo
