#include "mmvo/odometry/bundle_adjustment.h"

#include <gtest/gtest.h>

#include <random>

namespace mmvo {
namespace {

Pose3 CamFromRef(double yaw, Vec3 t) {
  Pose3 pose = Pose3::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitY()).toRotationMatrix();
  pose.translation() = t;
  return pose;
}

Measurement Observe(const StereoRig& rig, const Pose3& cam_from_ref, const Vec3& point,
                    bool stereo) {
  const Vec3 p = cam_from_ref * point;
  const Vec2 pixel = rig.left.Project(p);
  return {pixel, stereo ? pixel.x() - rig.Disparity(p.z()) : -1.0};
}

std::vector<Vec3> RandomPoints(int count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-2, 2), y(-1, 1), z(2, 9);
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  return points;
}

double PoseError(const Pose3& a, const Pose3& b) {
  return (a.translation() - b.translation()).norm() +
         RotationAngle(a.rotation().transpose() * b.rotation());
}

TEST(OptimizePose, ConvergesToTheTruePoseAndFlagsOutliers) {
  const StereoRig rig;
  const Pose3 truth = CamFromRef(0.05, Vec3(0.1, 0.02, -0.3));
  std::vector<PoseObservation> observations;
  const std::vector<Vec3> points = RandomPoints(150);
  for (size_t i = 0; i < points.size(); ++i) {
    Measurement m = Observe(rig, truth, points[i], i % 3 != 0);
    if (i % 10 == 0) m.pixel += Vec2(15, -9);  // gross outliers
    observations.push_back({points[i], m});
  }
  Pose3 estimate = CamFromRef(0.0, Vec3(0, 0, 0));  // 5 cm and 3 deg away
  const std::vector<bool> inlier = OptimizePose(rig, observations, {}, &estimate);
  EXPECT_LT(PoseError(estimate, truth), 1e-6);
  for (size_t i = 0; i < inlier.size(); ++i) EXPECT_EQ(inlier[i], i % 10 != 0) << i;
}

TEST(OptimizeLocalBundle, RecoversPosesAndPointsWithTheFirstPoseFixed) {
  const StereoRig rig;
  const std::vector<Pose3> truth{CamFromRef(0, Vec3::Zero()), CamFromRef(0.03, Vec3(0, 0, -0.4)),
                                 CamFromRef(0.06, Vec3(0.05, 0, -0.8))};
  const std::vector<Vec3> points = RandomPoints(120);
  LocalBundle bundle;
  bundle.cam_from_ref = {truth[0], CamFromRef(0.02, Vec3(0.02, 0.01, -0.35)),
                         CamFromRef(0.07, Vec3(0.0, -0.02, -0.85))};
  bundle.fixed = {true, false, false};
  std::mt19937 rng(9);
  std::normal_distribution<double> jitter(0, 0.03);
  for (size_t j = 0; j < points.size(); ++j) {
    bundle.points_ref.push_back(points[j] + Vec3(jitter(rng), jitter(rng), jitter(rng)));
    for (int c = 0; c < 3; ++c) {
      bundle.observations.push_back({c, int(j), Observe(rig, truth[c], points[j], j % 4 != 0)});
    }
  }
  const std::vector<bool> inlier = OptimizeLocalBundle(rig, {}, &bundle);
  for (int c = 0; c < 3; ++c) EXPECT_LT(PoseError(bundle.cam_from_ref[c], truth[c]), 1e-6) << c;
  for (size_t j = 0; j < points.size(); ++j)
    EXPECT_LT((bundle.points_ref[j] - points[j]).norm(), 1e-5);
  for (bool ok : inlier) EXPECT_TRUE(ok);
}

TEST(BundleAdjustmentOptions, BadValuesAreRejected) {
  BundleAdjustmentOptions o;
  o.pixel_sigma_px = 0;
  EXPECT_NE(o.Check(), "");
}

}  // namespace
}  // namespace mmvo
