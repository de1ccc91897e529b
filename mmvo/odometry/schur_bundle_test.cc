#include "mmvo/odometry/schur_bundle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace mmvo {
namespace {

Pose3 CamFromRef(double yaw, const Vec3& t) {
  return MakePose(Eigen::AngleAxisd(yaw, Vec3::UnitY()).toRotationMatrix(), t);
}

// Five key frames walking forward and turning (the two oldest fixed), 200 points seen by
// three to five of them, a third monocular, pixel noise of 0.5 px, one observation in twenty
// off by 10 px (the Huber loss' linear side), the poses and points started off the truth.
LocalBundle NoisyBundle(const StereoRig& rig, bool with_prior) {
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0, 0.5), jitter(0, 0.03);
  std::uniform_real_distribution<double> x(-2, 2), y(-1, 1), z(2, 9);
  LocalBundle bundle;
  std::vector<Pose3> truth;
  for (int c = 0; c < 5; ++c) {
    truth.push_back(CamFromRef(0.02 * c, Vec3(0.01 * c, 0, -0.3 * c)));
    const bool fixed = c < 2;
    bundle.cam_from_ref.push_back(
        fixed ? truth[size_t(c)]
              : CamFromRef(0.02 * c + 0.01, Vec3(0.01 * c + 0.02, -0.01, -0.3 * c + 0.03)));
    bundle.fixed.push_back(fixed);
  }
  for (int j = 0; j < 200; ++j) {
    const Vec3 point(x(rng), y(rng), z(rng));
    bundle.points_ref.push_back(point + Vec3(jitter(rng), jitter(rng), jitter(rng)));
    for (int c = j % 3; c < 5; ++c) {
      const Vec3 p = truth[size_t(c)] * point;
      Measurement m{rig.left.Project(p) + Vec2(noise(rng), noise(rng)), -1};
      if ((j + c) % 3 != 0) m.u_right = m.pixel.x() - rig.Disparity(p.z()) + noise(rng);
      if ((j * 5 + c) % 20 == 0) m.pixel.x() += 10;
      bundle.observations.push_back({c, j, m});
    }
  }
  if (with_prior) {
    bundle.prior_camera = 4;
    bundle.prior.cam_from_ref = truth[4];
    bundle.prior.pivot_ref = Vec3(0, 0, 5);
    bundle.prior.rotation_sigma_rad = 0.002;
    bundle.prior.position_sigma_m = 0.005;
  }
  return bundle;
}

double PoseDistance(const Pose3& a, const Pose3& b) {
  return (a.translation() - b.translation()).norm() +
         RotationAngle(a.rotation().transpose() * b.rotation());
}

class SchurBundle : public ::testing::TestWithParam<bool> {};

// The same model, damping and stopping rules as Ceres' Levenberg-Marquardt: iteration by
// iteration, up to and past where the cost stops falling, both land on the same bundle to
// round-off.
TEST_P(SchurBundle, TakesCeresStepsToRoundOff) {
  const StereoRig rig;
  for (int iterations = 1; iterations <= 8; ++iterations) {
    BundleAdjustmentOptions options;
    options.local_iterations = iterations;
    LocalBundle ours = NoisyBundle(rig, GetParam()), ceres = ours;
    const std::vector<bool> ours_inlier = OptimizeLocalBundle(rig, options, &ours);
    options.solver = "ceres";
    const std::vector<bool> ceres_inlier = OptimizeLocalBundle(rig, options, &ceres);
    for (size_t c = 0; c < ours.cam_from_ref.size(); ++c) {
      EXPECT_LT(PoseDistance(ours.cam_from_ref[c], ceres.cam_from_ref[c]), 1e-10)
          << iterations << " iterations, pose " << c;
    }
    double worst_point = 0;
    for (size_t j = 0; j < ours.points_ref.size(); ++j) {
      worst_point = std::max(worst_point, (ours.points_ref[j] - ceres.points_ref[j]).norm());
    }
    EXPECT_LT(worst_point, 1e-9) << iterations << " iterations";
    EXPECT_EQ(ours_inlier, ceres_inlier) << iterations << " iterations";
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutPrior, SchurBundle, ::testing::Bool());

TEST(SolveLocalBundleSchur, EachStepLowersTheCostAndFiveStepsNearlyConverge) {
  const StereoRig rig;
  BundleAdjustmentOptions options;
  LocalBundle bundle = NoisyBundle(rig, false);
  const std::vector<bool> all(bundle.observations.size(), true);
  double last_cost = 0;
  for (int iterations = 1; iterations <= 5; ++iterations) {
    LocalBundle trial = bundle;
    options.local_iterations = iterations;
    const SchurSolveSummary summary = SolveLocalBundleSchur(rig, options, all, &trial);
    EXPECT_LE(summary.final_cost, summary.initial_cost);
    if (iterations > 1) EXPECT_LE(summary.final_cost, last_cost) << iterations << " iterations";
    last_cost = summary.final_cost;
  }
  LocalBundle converged = bundle;
  options.local_iterations = 50;
  const double minimum = SolveLocalBundleSchur(rig, options, all, &converged).final_cost;
  EXPECT_LT(last_cost, minimum * 1.001) << "five iterations leave more than 0.1 % of the cost";
}

TEST(SolveLocalBundleSchur, AnInactiveObservationTakesNoPart) {
  // A gross outlier flagged inactive gives the result of a bundle without it.
  const StereoRig rig;
  const BundleAdjustmentOptions options;
  LocalBundle with = NoisyBundle(rig, false);
  with.observations[7].measurement.pixel += Vec2(80, -60);
  LocalBundle without = with;
  without.observations.erase(without.observations.begin() + 7);
  std::vector<bool> active(with.observations.size(), true);
  active[7] = false;
  SolveLocalBundleSchur(rig, options, active, &with);
  SolveLocalBundleSchur(rig, options, std::vector<bool>(without.observations.size(), true),
                        &without);
  for (size_t c = 0; c < with.cam_from_ref.size(); ++c) {
    EXPECT_LT(PoseDistance(with.cam_from_ref[c], without.cam_from_ref[c]), 1e-12) << c;
  }
}

TEST(SolveLocalBundleSchur, ABundleWithoutObservationsIsLeftAsItCame) {
  const StereoRig rig;
  LocalBundle bundle = NoisyBundle(rig, true);
  const LocalBundle start = bundle;
  const SchurSolveSummary summary =
      SolveLocalBundleSchur(rig, {}, std::vector<bool>(bundle.observations.size(), false), &bundle);
  EXPECT_EQ(summary.iterations, 0);
  for (size_t c = 0; c < bundle.cam_from_ref.size(); ++c) {
    EXPECT_TRUE(bundle.cam_from_ref[c].isApprox(start.cam_from_ref[c])) << c;
  }
  EXPECT_EQ(bundle.points_ref, start.points_ref);
}

TEST(BundleAdjustmentOptions, AnUnknownSolverIsRejected) {
  BundleAdjustmentOptions o;
  o.solver = "cholmod";
  EXPECT_NE(o.Check().find("solver must be mmvo or ceres"), std::string::npos) << o.Check();
}

}  // namespace
}  // namespace mmvo
