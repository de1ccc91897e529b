#include "mmvo/odometry/pose_bundle.h"

#include <gtest/gtest.h>

#include <random>

namespace mmvo {
namespace {

// 300 points 2-9 m ahead, a third monocular, 0.5 px noise, one in ten off by 12 px; the pose
// started 4 cm and 2 degrees off; optionally a prior near the truth.
struct NoisyPose {
  std::vector<PoseObservation> observations;
  Pose3 truth, start;
  PosePrior prior;
};

NoisyPose MakeNoisyPose(const StereoRig& rig) {
  std::mt19937 rng(23);
  std::normal_distribution<double> noise(0, 0.5);
  std::uniform_real_distribution<double> x(-2, 2), y(-1, 1), z(2, 9);
  NoisyPose p;
  p.truth = MakePose(Eigen::AngleAxisd(0.1, Vec3::UnitY()).toRotationMatrix(), Vec3(0.2, 0, -1));
  p.start = MakePose(Eigen::AngleAxisd(0.135, Vec3(0.2, 1, 0).normalized()).toRotationMatrix(),
                     Vec3(0.23, 0.02, -0.98));
  for (int j = 0; j < 300; ++j) {
    const Vec3 point(x(rng), y(rng), z(rng));
    const Vec3 cam = p.truth * point;
    Measurement m{rig.left.Project(cam) + Vec2(noise(rng), noise(rng)), -1};
    if (j % 3 != 0) m.u_right = m.pixel.x() - rig.Disparity(cam.z()) + noise(rng);
    if (j % 10 == 0) m.pixel.y() += 12;
    p.observations.push_back({point, m});
  }
  p.prior.cam_from_ref = p.truth;
  p.prior.pivot_ref = Vec3(0, 0, 5);
  p.prior.rotation_sigma_rad = 0.001;
  p.prior.position_sigma_m = 0.003;
  return p;
}

double PoseDistance(const Pose3& a, const Pose3& b) {
  return (a.translation() - b.translation()).norm() +
         RotationAngle(a.rotation().transpose() * b.rotation());
}

class PoseBundle : public ::testing::TestWithParam<bool> {};

// Ceres' model and loop: motion-only BA lands where Ceres' DENSE_QR lands, round by round and
// iteration by iteration, to round-off (QR against Cholesky of the same normal equations).
TEST_P(PoseBundle, TakesCeresStepsToRoundOff) {
  const StereoRig rig;
  const NoisyPose p = MakeNoisyPose(rig);
  const PosePrior* prior = GetParam() ? &p.prior : nullptr;
  for (int iterations = 1; iterations <= 10; ++iterations) {
    BundleAdjustmentOptions options;
    options.pose_iterations = iterations;
    Pose3 ours = p.start, ceres = p.start;
    const std::vector<bool> ours_inlier = OptimizePose(rig, p.observations, options, &ours, prior);
    options.solver = "ceres";
    const std::vector<bool> ceres_inlier =
        OptimizePose(rig, p.observations, options, &ceres, prior);
    EXPECT_LT(PoseDistance(ours, ceres), 1e-10) << iterations << " iterations";
    EXPECT_EQ(ours_inlier, ceres_inlier) << iterations << " iterations";
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutPrior, PoseBundle, ::testing::Bool());

TEST(SolvePoseOnly, ConvergesNearTheTruthAndOnlyLowersTheCost) {
  const StereoRig rig;
  const NoisyPose p = MakeNoisyPose(rig);
  BundleAdjustmentOptions options;
  options.pose_iterations = 20;
  Pose3 pose = p.start;
  const LmSummary summary = SolvePoseOnly(
      rig, options, p.observations, std::vector<bool>(p.observations.size(), true), nullptr, &pose);
  EXPECT_GT(summary.accepted, 0);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  EXPECT_LT(PoseDistance(pose, p.truth), 5e-3) << "300 points at 0.5 px pin the pose to mm";
}

TEST(SolvePoseOnly, InactiveObservationsTakeNoPart) {
  const StereoRig rig;
  NoisyPose p = MakeNoisyPose(rig);
  std::vector<bool> active(p.observations.size(), true);
  for (size_t i = 0; i < active.size(); i += 10) active[i] = false;  // the outliers
  Pose3 with = p.start;
  SolvePoseOnly(rig, {}, p.observations, active, nullptr, &with);
  std::vector<PoseObservation> kept;
  for (size_t i = 0; i < active.size(); ++i) {
    if (active[i]) kept.push_back(p.observations[i]);
  }
  Pose3 without = p.start;
  SolvePoseOnly(rig, {}, kept, std::vector<bool>(kept.size(), true), nullptr, &without);
  EXPECT_LT(PoseDistance(with, without), 1e-12);
}

}  // namespace
}  // namespace mmvo
