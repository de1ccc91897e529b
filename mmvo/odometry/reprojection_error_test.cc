#include "mmvo/odometry/reprojection_error.h"

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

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

// The automatic Jacobians against central differences, for the pose and the point blocks.
template <int N>
void CheckJacobians() {
  const StereoRig rig;
  const Measurement m{Vec2(300.2, 150.7), N == 3 ? 280.1 : -1.0};
  ceres::AutoDiffCostFunction<ReprojectionError<N>, N, 6, 3> cost(
      new ReprojectionError<N>(rig, m, 0.8));
  PoseParameters pose = ToParameters(SomePose());
  double point[3] = {0.4, 0.2, 3.0};
  std::vector<double*> parameters{pose.data(), point};
  ceres::NumericDiffOptions numeric;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(&cost, no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(parameters.data(), 1e-7, &results)) << results.error_log;
  EXPECT_LT(results.maximum_relative_error, 1e-7);
}

TEST(ReprojectionError, StereoJacobiansMatchNumericDifferences) { CheckJacobians<3>(); }
TEST(ReprojectionError, MonoJacobiansMatchNumericDifferences) { CheckJacobians<2>(); }

}  // namespace
}  // namespace mmvo
