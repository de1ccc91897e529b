#include "mmvo/odometry/pnp.h"

#include <gtest/gtest.h>

#include <random>

namespace mmvo {
namespace {

struct Correspondences {
  std::vector<Vec3> points;
  std::vector<Vec2> pixels;
  Pose3 cam_from_ref = Pose3::Identity();
};

// 200 points 2-10 m in front of a camera at a known pose; `outliers` of them get random pixels.
Correspondences Make(int outliers) {
  Correspondences c;
  c.cam_from_ref.linear() =
      Eigen::AngleAxisd(0.3, Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
  c.cam_from_ref.translation() = Vec3(-0.5, 0.1, 1.2);
  const PinholeCamera camera;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(20, 650), v(20, 360), z(2, 10);
  for (int i = 0; i < 200; ++i) {
    const Vec2 pixel(u(rng), v(rng));
    c.points.push_back(c.cam_from_ref.inverse() * camera.Unproject(pixel, z(rng)));
    c.pixels.push_back(i < outliers ? Vec2(u(rng), v(rng)) : pixel);
  }
  return c;
}

TEST(Pnp, RecoversThePoseDespiteAThirdOutliers) {
  const Correspondences c = Make(70);
  const PnpResult result = SolvePnpUsac(c.points, c.pixels, PinholeCamera{}, {});
  ASSERT_TRUE(result.ok);
  EXPECT_LT((result.cam_from_ref.translation() - c.cam_from_ref.translation()).norm(), 1e-6);
  EXPECT_LT(RotationAngle(result.cam_from_ref.rotation().transpose() * c.cam_from_ref.rotation()),
            1e-6);
  int outliers_kept = 0;
  for (int i : result.inliers) outliers_kept += i < 70;
  EXPECT_LE(outliers_kept, 1) << "a random pixel lands within 2 px of its projection rarely";
  EXPECT_GE(result.inliers.size(), 129u);
}

TEST(Pnp, SameSeedSameAnswer) {
  const Correspondences c = Make(90);
  const PnpResult a = SolvePnpUsac(c.points, c.pixels, PinholeCamera{}, {});
  const PnpResult b = SolvePnpUsac(c.points, c.pixels, PinholeCamera{}, {});
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_TRUE(a.cam_from_ref.isApprox(b.cam_from_ref, 0));
}

TEST(Pnp, TooFewPointsAndBadOptions) {
  const Correspondences c = Make(0);
  EXPECT_FALSE(SolvePnpUsac({c.points.begin(), c.points.begin() + 4},
                            {c.pixels.begin(), c.pixels.begin() + 4}, PinholeCamera{}, {})
                   .ok);
  PnpOptions bad;
  bad.confidence = 1.5;
  EXPECT_THROW(SolvePnpUsac(c.points, c.pixels, PinholeCamera{}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
