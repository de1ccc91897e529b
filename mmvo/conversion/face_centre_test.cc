#include "mmvo/conversion/face_centre.h"

#include <gtest/gtest.h>

#include <random>

namespace mmvo {
namespace {

// Points on the faces of an upright box (centre on the floor plane z = 0, yaw about z) that a
// camera at `camera` sees, each pushed along its ray by Gaussian depth noise.
std::vector<RayPoint> BoxFacePoints(const Vec2& centre, double yaw, const Vec2& half,
                                    const Vec3& camera, double sigma_z, int per_face,
                                    std::mt19937* random) {
  std::normal_distribution<double> noise(0, sigma_z);
  std::uniform_real_distribution<double> along(-1, 1), height(0.1, 0.9);
  const Vec2 x(std::cos(yaw), std::sin(yaw)), y(-std::sin(yaw), std::cos(yaw));
  std::vector<RayPoint> points;
  for (int face = 0; face < 4; ++face) {
    const Vec2 normal = (face < 2 ? x : y) * (face % 2 == 0 ? 1 : -1);
    const Vec2 tangent = face < 2 ? y : x;
    const double h = face < 2 ? half.x() : half.y(), t = face < 2 ? half.y() : half.x();
    if (normal.dot(camera.head<2>() - centre) <= h) continue;
    for (int k = 0; k < per_face; ++k) {
      const Vec2 p = centre + normal * h + tangent * (t * along(*random));
      const Vec3 on_face(p.x(), p.y(), height(*random));
      const Vec3 ray = (on_face - camera).normalized();
      points.push_back({on_face + noise(*random) * ray, sigma_z});
    }
  }
  return points;
}

TEST(FaceCentre, TwoFacesPlaceTheCentreAndOneFaceOnlyAlongItsNormal) {
  std::mt19937 random(3);
  const Vec2 centre(6, 1), half(0.3, 0.45);
  const Vec3 up = Vec3::UnitZ();
  // Two faces seen (the camera off a corner): the centre found from a guess 0.2 m off.
  const Vec3 corner_camera(2, -2, 0.45);
  const auto two = BoxFacePoints(centre, 0.3, half, corner_camera, 0.002, 40, &random);
  const auto m = MeasureBoxCentre(two, corner_camera, up, Vec3(std::cos(0.3), std::sin(0.3), 0),
                                  half, Vec3(6.15, 1.1, 0), {});
  ASSERT_TRUE(m);
  const auto [e1, e2] = FloorBasis(up);
  const Vec2 truth(e1.dot(Vec3(6, 1, 0)), e2.dot(Vec3(6, 1, 0)));
  EXPECT_LT((m->centre - truth).norm(), 0.005);
  EXPECT_GT(m->information.determinant(), 0);
  // One face seen (the camera straight in front of the -x face): along x only.
  const Vec3 front_camera(2, 1, 0.45);
  const auto one = BoxFacePoints(centre, 0, half, front_camera, 0.002, 60, &random);
  const auto f =
      MeasureBoxCentre(one, front_camera, up, Vec3::UnitX(), half, Vec3(6.1, 1.2, 0), {});
  ASSERT_TRUE(f);
  const Vec3 found = f->centre.x() * e1 + f->centre.y() * e2;
  EXPECT_NEAR(found.x(), 6.0, 0.005) << "along the face's normal";
  EXPECT_NEAR(found.y(), 1.2, 0.005) << "across it the guess stays";
  const Vec2 across(e1.y(), e2.y());  // world y in floor coordinates
  EXPECT_LT(across.dot(f->information * across), 1e-3 * f->information.trace());
}

TEST(FaceCentre, PointsOffThePredictedBoxAreLeftOut) {
  std::mt19937 random(11);
  const Vec2 centre(5, 0), half(0.3, 0.3);
  const Vec3 camera(0, 0, 0.45), up = Vec3::UnitZ();
  std::vector<RayPoint> points = BoxFacePoints(centre, 0, half, camera, 0.01, 30, &random);
  // A wall 1.5 m behind the box, beside it in the image: as many points as the box's.
  for (int k = 0; k < 30; ++k) points.push_back({Vec3(6.8, 0.6 + 0.02 * k, 0.5), 0.02});
  const auto m = MeasureBoxCentre(points, camera, up, Vec3::UnitX(), half, Vec3(5.05, 0, 0), {});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->points, 30);
  const auto [e1, e2] = FloorBasis(up);
  EXPECT_NEAR((m->centre.x() * e1 + m->centre.y() * e2).x(), 5.0, 0.01);
  CentreMeasureOptions no_gate;
  no_gate.gate_m = 10;
  EXPECT_EQ(
      MeasureBoxCentre(points, camera, up, Vec3::UnitX(), half, Vec3(5.05, 0, 0), no_gate)->points,
      60)
      << "the gate is what left them out";
}

TEST(FaceCentre, DepthNoiseAveragesDownAsItsSigmaSays) {
  std::mt19937 random(5);
  const Vec2 centre(7, 0), half(0.3, 0.3);
  const Vec3 camera(0, -1.5, 0.45);
  double sum_sq = 0, predicted_variance = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const auto points = BoxFacePoints(centre, 0, half, camera, 0.3, 20, &random);
    const auto m =
        MeasureBoxCentre(points, camera, Vec3::UnitZ(), Vec3::UnitX(), half, Vec3(7, 0, 0), {});
    ASSERT_TRUE(m);
    const auto [e1, e2] = FloorBasis(Vec3::UnitZ());
    const Vec2 truth(e1.dot(Vec3(7, 0, 0)), e2.dot(Vec3(7, 0, 0)));
    sum_sq += (m->centre - truth).squaredNorm() / trials;
    predicted_variance += m->information.inverse().trace() / trials;
  }
  // 0.3 m depth noise over ~40 points: a few centimetres, as the information matrix says
  // (within a third: the Huber weights and the nearest-face choice shift it a little).
  EXPECT_LT(std::sqrt(sum_sq), 0.08);
  EXPECT_NEAR(std::sqrt(sum_sq), std::sqrt(predicted_variance),
              0.35 * std::sqrt(predicted_variance));
}

TEST(FaceCentre, TheSmootherRemovesADriftTheMeasurementsShow) {
  // The odometry's centre drifts linearly by 0.3 m over 4 s; the measurements are noisy by
  // 5 cm about the truth. The smoothed offsets follow the drift to about two centimetres: the
  // random walk's smoother at 30 frames/s settles near sqrt(q r / 2) per axis, 1.5 cm.
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, 0.05);
  std::vector<CentreSample> samples;
  std::vector<Vec2> drift;
  for (int i = 0; i < 120; ++i) {
    const double t = i / 30.0;
    const Vec2 truth(5 + 0.1 * t, 1), d(0.075 * t, -0.02 * t);
    CentreMeasurement m;
    m.centre = truth + Vec2(noise(random), noise(random));
    m.information = Mat2::Identity() / (0.05 * 0.05);
    samples.push_back({t, truth + d, m, false, /*odometry_sigma_m=*/1.0});
    drift.push_back(-d);
  }
  const std::vector<Vec2> offsets = SmoothCentreOffsets(samples, CentreModel{});
  double sum_sq = 0;
  for (size_t i = 0; i < offsets.size(); ++i) sum_sq += (offsets[i] - drift[i]).squaredNorm();
  EXPECT_LT(std::sqrt(sum_sq / offsets.size()), 0.025);
  // Without measurements: no offset.
  for (CentreSample& s : samples) s.measured.reset();
  for (const Vec2& o : SmoothCentreOffsets(samples, CentreModel{})) EXPECT_EQ(o, Vec2::Zero());
}

}  // namespace
}  // namespace mmvo
