#include "mmvo/segmentation/correspondence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "mmvo/io/input_error.h"
#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

TEST(FitRigidMotion, ExactOnNoiseFreePoints) {
  SyntheticSegmentationOptions options;
  options.motions = {{50, Vec3(0, 0, 4), 1.0, Vec3(0.1, -0.2, 0.3), Vec3(0.05, 0.2, -0.1)}};
  options.sigma_at_1m = 0;
  const auto c = MakeSyntheticCase(options);
  std::vector<int> all(c.correspondences.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  Pose3 motion;
  ASSERT_TRUE(FitRigidMotion(c.correspondences, all, &motion));
  EXPECT_TRUE(motion.isApprox(c.motions[0], 1e-9));
  const std::vector<int> three{0, 7, 19};
  ASSERT_TRUE(FitRigidMotion(c.correspondences, three, &motion));
  EXPECT_TRUE(motion.isApprox(c.motions[0], 1e-9)) << "three points are enough";
}

TEST(FitRigidMotion, ExactOnNoiseFreePointsWithAlongRayNoise) {
  SyntheticSegmentationOptions options;
  options.motions = {{40, Vec3(0.5, 0, 5), 1.5, Vec3(0.1, -0.2, 0.3), Vec3(0.05, 0.2, -0.1)}};
  options.sigma_at_1m = 0;
  auto c = MakeSyntheticCase(options);
  for (size_t i = 0; i < c.correspondences.size(); ++i) {
    c.correspondences[i].sigma = 0.001 * (1 + i % 3);
    c.correspondences[i].sigma_ray = 0.05 * (1 + i % 5);
  }
  std::vector<int> all(c.correspondences.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  Pose3 motion;
  ASSERT_TRUE(FitRigidMotion(c.correspondences, all, &motion));
  EXPECT_TRUE(motion.isApprox(c.motions[0], 1e-9));
}

// A box face 5.4 m away seen by stereo: 11 points over 0.15 x 0.24 m, along-ray sigma 23
// times the across one, noise from both key frames (`noisy`) or none (`exact`).
struct FarPatch {
  Pose3 motion = Pose3::Identity();
  std::vector<Correspondence> exact, noisy;
  std::vector<int> indices;
};

FarPatch MakeFarPatch() {
  FarPatch patch;
  std::mt19937 generator(7);
  std::normal_distribution<double> unit;
  patch.motion.linear() =
      Eigen::AngleAxisd(0.03, Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
  patch.motion.translation() = Vec3(0.05, -0.01, 0.12);
  // Half of each variance from each key frame, along and across that frame's ray.
  auto noise = [&](const Vec3& ray) {
    const Vec3 along = ray.normalized(), across = along.unitOrthogonal();
    const Vec3 other = along.cross(across);
    const double along_draw = unit(generator), across_draw = unit(generator);
    const double other_draw = unit(generator);
    return Vec3(std::sqrt(0.5) * (0.26 * along_draw * along + 0.011 * across_draw * across +
                                  0.011 * other_draw * other));
  };
  for (int i = 0; i < 11; ++i) {
    const Vec3 from(0.6 + 0.05 * (i % 4), -0.1 + 0.12 * (i / 4), 5.4 + 0.02 * (i % 3));
    Correspondence c{from, patch.motion * from, 0.011, 0.26};
    patch.exact.push_back(c);
    c.from += noise(c.from);
    c.to += noise(c.to);
    patch.noisy.push_back(c);
    patch.indices.push_back(i);
  }
  return patch;
}

// The weighted Kabsch start is far from the fit here, and two Gauss-Newton steps still leave a
// large next step: a fixed small step count is not enough, the fit must be the fixed point.
TEST(FitRigidMotion, ConvergesOnASmallFarPatch) {
  const FarPatch patch = MakeFarPatch();
  Pose3 fit;
  ASSERT_TRUE(FitRigidMotion(patch.exact, patch.indices, &fit));
  EXPECT_TRUE(fit.isApprox(patch.motion, 1e-9));
  ASSERT_TRUE(FitRigidMotion(patch.noisy, patch.indices, &fit));
  EXPECT_LT(RefinementStepChi2(patch.noisy, patch.indices, fit), 1e-6) << "not the fixed point";
  EXPECT_GT(RefinementStepChi2(patch.noisy, patch.indices, patch.motion), 1e-3)
      << "the true motion should not be a fixed point of noisy points";
  // Kabsch and two steps, one at a time (an infinite tolerance stops after one step).
  const double one_step = std::numeric_limits<double>::infinity();
  Pose3 two_steps = Pose3::Identity();
  two_steps.matrix()(0, 0) = std::numeric_limits<double>::quiet_NaN();  // start from Kabsch
  ASSERT_TRUE(RefineRigidMotion(patch.noisy, patch.indices, &two_steps, one_step));
  ASSERT_TRUE(RefineRigidMotion(patch.noisy, patch.indices, &two_steps, one_step));
  EXPECT_GT(RefinementStepChi2(patch.noisy, patch.indices, two_steps), 0.1)
      << "two steps were not enough here, which is why the fit now converges";
}

TEST(RefineRigidMotion, StartsFromTheGivenMotion) {
  const FarPatch patch = MakeFarPatch();
  Pose3 fit;
  ASSERT_TRUE(FitRigidMotion(patch.noisy, patch.indices, &fit));
  // One step from the fixed point stays near it; one step from Kabsch would not.
  const double one_step = std::numeric_limits<double>::infinity();
  Pose3 refined = fit;
  ASSERT_TRUE(RefineRigidMotion(patch.noisy, patch.indices, &refined, one_step));
  // One step from Kabsch lands 0.17 away (matrix norm); from the fit, 7e-6.
  EXPECT_LT((refined.matrix() - fit.matrix()).norm(), 1e-4);
  // From the true motion, to the same fixed point.
  refined = patch.motion;
  ASSERT_TRUE(RefineRigidMotion(patch.noisy, patch.indices, &refined));
  EXPECT_LT(RefinementStepChi2(patch.noisy, patch.indices, refined), 1e-6);
  EXPECT_TRUE(refined.isApprox(fit, 1e-4));
  // A start that is not finite: FitRigidMotion's Kabsch start and result.
  refined = Pose3::Identity();
  refined.matrix()(1, 2) = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(RefineRigidMotion(patch.noisy, patch.indices, &refined));
  EXPECT_TRUE(refined.matrix() == fit.matrix());
}

TEST(RefineRigidMotion, FitsIsotropicNoiseExactlyFromAnyStart) {
  const FarPatch patch = MakeFarPatch();
  std::vector<Correspondence> isotropic = patch.noisy;
  for (Correspondence& c : isotropic) c.sigma_ray = 0;
  Pose3 kabsch, from_far = Pose3::Identity();
  from_far.translation() = Vec3(5, 5, 5);
  ASSERT_TRUE(FitRigidMotion(isotropic, patch.indices, &kabsch));
  ASSERT_TRUE(RefineRigidMotion(isotropic, patch.indices, &from_far));
  EXPECT_TRUE(from_far.matrix() == kabsch.matrix());
}

TEST(RefineRigidMotion, LeavesTheStartForCollinearOrTooFewPoints) {
  const std::vector<Correspondence> line{{Vec3(0, 0, 4), Vec3(0, 0, 4)},
                                         {Vec3(1, 0, 4), Vec3(1, 0, 4)},
                                         {Vec3(2, 0, 4), Vec3(2, 0, 4)}};
  Pose3 start = Pose3::Identity();
  start.translation() = Vec3(1, 2, 3);
  Pose3 motion = start;
  EXPECT_FALSE(RefineRigidMotion(line, std::vector<int>{0, 1, 2}, &motion));
  EXPECT_TRUE(motion.matrix() == start.matrix());
  EXPECT_FALSE(RefineRigidMotion(line, std::vector<int>{0, 1}, &motion));
  EXPECT_TRUE(motion.matrix() == start.matrix());
}

TEST(FitRigidMotion, AlongRayNoiseWeighsLessThanCrossRayNoise) {
  // Four points; the last one is displaced 0.1 m, once along its ray and once across it. The
  // fit should follow the displacement where it is certain (across) and shrug it off along.
  const double along_sigma = 1.0, across_sigma = 0.001;
  std::vector<Correspondence> base{{Vec3(-1, 0, 4), Vec3(-1, 0, 4)},
                                   {Vec3(1, 0, 4), Vec3(1, 0, 4)},
                                   {Vec3(0, 1, 4), Vec3(0, 1, 4)},
                                   {Vec3(0, -1, 4), Vec3(0, -1, 4)}};
  for (auto& c : base) c.sigma = across_sigma, c.sigma_ray = along_sigma;
  const std::vector<int> all{0, 1, 2, 3};
  auto moved_by = [&](const Vec3& shift) {
    auto c = base;
    c[3].to += shift;
    Pose3 motion;
    EXPECT_TRUE(FitRigidMotion(c, all, &motion));
    return (motion * base[3].from - base[3].from).norm();
  };
  const Vec3 ray = base[3].to.normalized();
  EXPECT_LT(moved_by(0.1 * ray), 0.01) << "along the ray: mostly ignored";
  EXPECT_GT(moved_by(Vec3(0.1, 0, 0)), 0.02) << "across the ray: followed";
}

TEST(NormalisedResidual2, SplitsAlongAndAcrossTheRay) {
  Correspondence c{Vec3(0, 0, 5), Vec3(0, 0, 5), 0.01, 0.1};
  const Pose3 along(Eigen::Translation3d(0, 0, 0.2));
  const Pose3 across(Eigen::Translation3d(0.02, 0, 0));
  EXPECT_NEAR(NormalisedResidual2(c, along), 4.0, 1e-9) << "(0.2 / 0.1)^2";
  EXPECT_NEAR(NormalisedResidual2(c, across), 4.0, 1e-9) << "(0.02 / 0.01)^2";
}

TEST(NormalisedResidual2, EachKeyFrameAddsHalfTheAlongRayVarianceOnItsOwnRay) {
  // The point is seen straight ahead in the first key frame and straight to the right in the
  // second: an error along x is along the second ray only, so its variance is
  // sigma^2 + (sigma_ray^2 - sigma^2) / 2.
  const Correspondence c{Vec3(0, 0, 5), Vec3(5, 0, 0), 0.01, 0.1};
  const Pose3 shift(Eigen::Translation3d(5.1, 0, -5));
  const double variance = 0.01 * 0.01 + (0.1 * 0.1 - 0.01 * 0.01) / 2;
  EXPECT_NEAR(NormalisedResidual2(c, shift), 0.1 * 0.1 / variance, 1e-9);
}

TEST(CheckCorrespondences, RefusesNonFiniteCoordinatesAndSigmas) {
  std::vector<Correspondence> c{{Vec3(0, 0, 1), Vec3(0, 0, 1)}, {Vec3(1, 0, 1), Vec3(1, 0, 1)}};
  EXPECT_NO_THROW(CheckCorrespondences(c));
  c[1].sigma = 0;
  EXPECT_THROW(CheckCorrespondences(c), std::invalid_argument);
  c[1].sigma = 0.01;
  c[1].to.x() = std::nan("");
  EXPECT_THROW(CheckCorrespondences(c), std::invalid_argument);
}

TEST(StereoCorrespondence, AddsTheTwoKeyFramesVariances) {
  const Correspondence c = StereoCorrespondence(Vec3(0, 0, 3), 0.03, Vec3(0, 0, 4), 0.04, 300, 0.3);
  EXPECT_NEAR(c.sigma_ray, 0.05, 1e-12);
  EXPECT_NEAR(c.sigma, std::hypot(3 * 0.3 / 300, 4 * 0.3 / 300), 1e-12);
  EXPECT_THROW(StereoCorrespondence(Vec3(0, 0, 0), 0.03, Vec3(0, 0, 4), 0.04, 300, 0.3),
               std::invalid_argument);
}

TEST(FitRigidMotion, TooFewOrCollinearPointsHaveNoMotion) {
  std::vector<Correspondence> line;
  for (int i = 0; i < 5; ++i) line.push_back({Vec3(i, 2 * i, 3), Vec3(i, 2 * i, 3.5)});
  const std::vector<int> all{0, 1, 2, 3, 4}, two{0, 1};
  Pose3 motion;
  EXPECT_FALSE(FitRigidMotion(line, all, &motion));
  EXPECT_FALSE(FitRigidMotion(line, two, &motion));
}

TEST(NormalisedResidual2, IsTheSquaredDistanceOverSigma) {
  const Correspondence c{Vec3(1, 2, 3), Vec3(1, 2, 3.3), 0.1};
  EXPECT_NEAR(NormalisedResidual2(c, Pose3::Identity()), 9.0, 1e-9);
}

std::filesystem::path Write(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / "mmvo_correspondences.txt";
  std::ofstream(path) << text;
  return path;
}

TEST(ReadCorrespondences, ReadsNumbersSigmaAndComments) {
  const auto c =
      ReadCorrespondences(Write("# x y z x' y' z' sigma\n\n1 2 3 4 5 6\n"
                                "0 0 1 0 0 1.1 0.05  # near\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].to, Vec3(4, 5, 6));
  EXPECT_DOUBLE_EQ(c[0].sigma, 0.01);
  EXPECT_DOUBLE_EQ(c[1].sigma, 0.05);
}

TEST(ReadCorrespondences, ReadsTheAlongRaySigma) {
  const auto c = ReadCorrespondences(Write("1 2 3 4 5 6 0.01 0.2\n1 2 3 4 5 6\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].sigma_ray, 0.2);
  EXPECT_DOUBLE_EQ(c[1].SigmaRay(), 0.01) << "no sigma_ray: isotropic";
}

TEST(ReadCorrespondences, BadLinesNameTheLine) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([] { ReadCorrespondences(Write("1 2 3 4 5 6\n1 2 3\n")); },
              ThrowsMessage<InputError>(HasSubstr("mmvo_correspondences.txt:2: only 3 numbers")));
  EXPECT_THAT([] { ReadCorrespondences(Write("1 2 3 4 5 6 0.1 0.2 9\n")); },
              ThrowsMessage<InputError>(HasSubstr(":1: unexpected '9'")));
  EXPECT_THAT([] { ReadCorrespondences(Write("1 2 3 4 5 6 0.1 0\n")); },
              ThrowsMessage<InputError>(HasSubstr(":1: sigma_ray must be > 0")));
  EXPECT_THAT([] { ReadCorrespondences(Write("1 2 3 4 5 x\n")); },
              ThrowsMessage<InputError>(HasSubstr(":1: unexpected 'x'")));
  EXPECT_THAT([] { ReadCorrespondences(Write("1 2 3 4 5 6 -1\n")); },
              ThrowsMessage<InputError>(HasSubstr(":1: sigma must be > 0")));
  EXPECT_THROW(ReadCorrespondences("/nonexistent/c.txt"), InputError);
}

}  // namespace
}  // namespace mmvo
