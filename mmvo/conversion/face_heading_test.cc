// Known answers for the faces' heading: a box's two faces turned about up, the offset of a
// body's axes from them up to a quarter turn, the windowed median, and the turn about a point.
#include "mmvo/conversion/face_heading.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace mmvo {
namespace {

constexpr double kDeg = M_PI / 180;
const Vec3 kUp = Vec3::UnitZ();

// Two faces of a 1.0 x 0.6 m box standing at (4, 1), turned by `yaw` about up: 10 cm grids.
std::vector<Vec3> TwoFaces(double yaw) {
  const Mat3 turn = AxisAngle(kUp, yaw);
  std::vector<Vec3> points;
  for (int i = 0; i <= 10; ++i) {
    for (int k = 0; k <= 10; ++k) {
      points.push_back(Vec3(4, 1, 0) + turn * Vec3(-0.5 + 0.1 * i, -0.3, 0.1 * k));
      if (i <= 6) points.push_back(Vec3(4, 1, 0) + turn * Vec3(0.5, -0.3 + 0.1 * i, 0.1 * k));
    }
  }
  return points;
}

// The angle of a floor direction from x, up to a quarter turn, in [0, 90) deg.
double QuarterDeg(const Vec3& direction) {
  const double deg = std::atan2(direction.y(), direction.x()) / kDeg;
  return deg - 90 * std::floor(deg / 90);
}

TEST(FaceHeading, TheFacesOfATurnedBoxGiveItsHeading) {
  for (double yaw_deg : {0.0, 12.3, 30.0, 77.7, 101.0}) {
    const std::optional<FaceHeading> faces =
        MeasureFaceHeading(TwoFaces(yaw_deg * kDeg), 0.01, kUp, OriginOptions{}, 30, 0.5);
    ASSERT_TRUE(faces) << yaw_deg;
    // Within a tenth of the 1 deg search step: the step's score is interpolated.
    EXPECT_NEAR(QuarterDeg(faces->direction_world), yaw_deg - 90 * std::floor(yaw_deg / 90), 0.1)
        << yaw_deg;
    EXPECT_GT(faces->fit, 0.9);
    EXPECT_NEAR(faces->direction_world.z(), 0, 1e-12);
  }
}

TEST(FaceHeading, PointsThatLineNoBoxOrTooFewGiveNone) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), radius(0, 1);
  std::vector<Vec3> disc;  // a filled disc: no sides to line
  for (int i = 0; i < 400; ++i) {
    const double a = angle(random), r = std::sqrt(radius(random));
    disc.emplace_back(r * std::cos(a), r * std::sin(a), 0);
  }
  EXPECT_FALSE(MeasureFaceHeading(disc, 0.01, kUp, OriginOptions{}, 30, 0.5));
  const std::vector<Vec3> box = TwoFaces(0);
  const std::vector<Vec3> few(box.begin(), box.begin() + 20);
  EXPECT_FALSE(MeasureFaceHeading(few, 0.01, kUp, OriginOptions{}, 30, 0.5));
}

TEST(FaceHeading, TheOffsetIsTheTurnOntoTheFacesUpToAQuarter) {
  FaceHeading faces;
  const Mat3 body = AxisAngle(kUp, 10 * kDeg);
  const auto offset_deg = [&](double faces_deg) {
    faces.direction_world = AxisAngle(kUp, faces_deg * kDeg) * Vec3::UnitX();
    return HeadingOffset(body, faces, kUp) / kDeg;
  };
  EXPECT_NEAR(offset_deg(40), 30, 1e-9);
  EXPECT_NEAR(offset_deg(100), 0, 1e-9);   // a quarter turn further: the same faces
  EXPECT_NEAR(offset_deg(60), -40, 1e-9);  // 50 deg is closer as -40
  EXPECT_NEAR(offset_deg(-20), -30, 1e-9);
  // A tilted body: its x axis projected on the floor.
  const Mat3 tilted = AxisAngle(Vec3::UnitY(), 20 * kDeg) * body;
  const double projected_deg = std::atan2(tilted(1, 0), tilted(0, 0)) / kDeg;
  faces.direction_world = AxisAngle(kUp, 15 * kDeg) * Vec3::UnitX();
  EXPECT_NEAR(HeadingOffset(tilted, faces, kUp) / kDeg, 15 - projected_deg, 1e-9);
}

TEST(FaceHeading, TheSigmaFollowsTheDepthNoiseAndThePoints) {
  const std::vector<Vec3> box = TwoFaces(0);
  const std::optional<FaceHeading> faces =
      MeasureFaceHeading(box, 0.05, kUp, OriginOptions{}, 30, 0.5);
  ASSERT_TRUE(faces);
  Vec2 centre = Vec2::Zero();
  for (const Vec3& p : box) centre += p.head<2>() / double(box.size());
  double spread = 0;
  for (const Vec3& p : box) spread += (p.head<2>() - centre).squaredNorm() / double(box.size());
  EXPECT_NEAR(faces->sigma_rad, 0.05 / std::sqrt(double(box.size()) * spread), 1e-12);
}

// Samples 1/30 s apart with the given offsets and sigmas [deg].
std::vector<OffsetSample> Samples(const std::vector<std::optional<double>>& offsets_deg,
                                  const std::vector<double>& sigmas_deg) {
  std::vector<OffsetSample> samples;
  for (size_t i = 0; i < offsets_deg.size(); ++i) {
    samples.push_back({double(i) / 30,
                       offsets_deg[i] ? std::optional(*offsets_deg[i] * kDeg) : std::nullopt,
                       sigmas_deg[i] * kDeg});
  }
  return samples;
}

double Deg(const std::optional<double>& rad) { return *rad / kDeg; }

OffsetModel Model(double drift_rad_per_sqrt_s, double jump_rad, double huber_sigmas) {
  OffsetModel model;
  model.drift_rad_per_sqrt_s = drift_rad_per_sqrt_s;
  model.jump_rad = jump_rad;
  model.huber_sigmas = huber_sigmas;
  return model;
}

TEST(FaceHeading, AConstantOffsetIsFoundThroughTheNoise) {
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0, 2);
  std::vector<std::optional<double>> offsets;
  for (int i = 0; i < 300; ++i) offsets.push_back(3 + noise(random));
  const auto turns =
      SmoothOffsets(Samples(offsets, std::vector<double>(300, 2)), Model(0.1 * kDeg, 0, 3), false);
  // 300 samples of 2 deg: the mean to about 0.12 deg (the random walk allows a little more).
  for (size_t i = 0; i < turns.size(); i += 50) EXPECT_NEAR(Deg(turns[i]), 3, 0.4) << i;
}

TEST(FaceHeading, LaterSureHeadingsCorrectEarlierUnsureOnes) {
  // Ten unsure samples at 10 deg (sigma 8), then sure ones at 2 deg (sigma 0.5).
  std::vector<std::optional<double>> offsets(10, 10.0);
  std::vector<double> sigmas(10, 8.0);
  for (int i = 0; i < 50; ++i) offsets.push_back(2.0), sigmas.push_back(0.5);
  const auto samples = Samples(offsets, sigmas);
  const auto offline = SmoothOffsets(samples, Model(1 * kDeg, 0, 3), false);
  // The smoother carries the sure ones back, within what the random walk allows over 1/3 s.
  EXPECT_NEAR(Deg(offline[0]), 2, 0.5);
  const auto online = SmoothOffsets(samples, Model(1 * kDeg, 0, 3), true);
  EXPECT_NEAR(Deg(online[0]), 10, 1e-9);  // the filter knows only the first
  EXPECT_NEAR(Deg(online[59]), 2, 0.3);
}

TEST(FaceHeading, AnOutlierPullsNoHarderThanTheBound) {
  std::vector<std::optional<double>> offsets(30, 0.0);
  offsets[20] = 40.0;
  const auto samples = Samples(offsets, std::vector<double>(30, 1));
  const auto huber = SmoothOffsets(samples, Model(0.5 * kDeg, 0, 3), true);
  const auto plain = SmoothOffsets(samples, Model(0.5 * kDeg, 0, 1000), true);
  EXPECT_LT(std::abs(Deg(huber[20])), 0.5);
  EXPECT_GT(std::abs(Deg(plain[20])), 2);
}

TEST(FaceHeading, OfflineACauchyStrayPullsLessTheFartherItIs) {
  // Sure headings at 0 (sigma 1 deg), one stray at 15 deg: Huber at 3 sigmas still weighs it by
  // 3 / 15; Cauchy at 2 sigmas by 1 / (1 + 7.5^2), about 1/57.
  std::vector<std::optional<double>> offsets(30, 0.0);
  offsets[20] = 15.0;
  const auto samples = Samples(offsets, std::vector<double>(30, 1));
  OffsetModel model = Model(2 * kDeg, 0, 3);
  const double huber = Deg(SmoothOffsets(samples, model, false)[20]);
  model.cauchy_sigmas = 2;
  const double cauchy = Deg(SmoothOffsets(samples, model, false)[20]);
  EXPECT_GT(huber, 0.4);
  EXPECT_LT(cauchy, 0.1);
  // Near ones weigh almost fully: a heading at 1 sigma weighs 1 / 1.25.
  offsets[20] = 1.0;
  const double near =
      Deg(SmoothOffsets(Samples(offsets, std::vector<double>(30, 1)), model, false)[20]);
  EXPECT_GT(near, 0.05);
}

// A body that drives straight for 2 s, turns a corner at 90 deg/s for 1 s and drives on for 2 s,
// seen by an exact odometry and by faces at the true offset, 0 (sigma 3 deg), every frame.
std::vector<OffsetSample> CornerSamples() {
  std::vector<OffsetSample> samples =
      Samples(std::vector<std::optional<double>>(150, 0.0), std::vector<double>(150, 3));
  for (size_t i = 0; i < samples.size(); ++i) {
    const double t = samples[i].time_s;
    samples[i].odometry_yaw_rad = 90 * kDeg * std::clamp(t - 2, 0.0, 1.0);
  }
  return samples;
}

double RmsDeg(const std::vector<std::optional<double>>& offsets) {
  double sum = 0;
  for (const auto& o : offsets) sum += Deg(o) * Deg(o);
  return std::sqrt(sum / double(offsets.size()));
}

TEST(FaceHeading, ARobustTurnRateTermLetsABodyTurnACorner) {
  // A turn rate held to 30 deg/s^2: quadratic, the corner's two jumps of 90 deg/s are smoothed
  // over by the offsets (they move degrees off the true 0); Huber at 1 sigma, each jump costs
  // linearly and the faces hold the offsets near 0.
  OffsetModel model = Model(5 * kDeg, 0, 3);
  model.turn_accel_rad_s2 = 30 * kDeg;
  const double quadratic = RmsDeg(SmoothOffsets(CornerSamples(), model, false));
  model.turn_accel_huber_sigmas = 1;
  const double robust = RmsDeg(SmoothOffsets(CornerSamples(), model, false));
  EXPECT_GT(quadratic, 2.0);
  EXPECT_LT(robust, 0.5 * quadratic);
}

TEST(FaceHeading, ARobustTurnRateTermStillSmoothsANoisyOdometry) {
  // A constant spin of 25 deg/s whose odometry is noisy (1 deg per frame, independent), with no
  // faces but at the first and last frames: the turn-rate term carries the spin, quadratic or
  // robust alike (the noise lies within its sigmas).
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0, 1);
  std::vector<std::optional<double>> faces(90);
  std::vector<double> truth;
  std::vector<OffsetSample> samples = Samples(faces, std::vector<double>(90, 1));
  samples.front().offset_rad = 0, samples.back().offset_rad = 0;
  for (auto& s : samples) {
    const double error = noise(random) * kDeg;
    s.odometry_yaw_rad = 25 * kDeg * s.time_s + error;
    truth.push_back(-error);  // the offset that puts the body back on its spin
  }
  auto rms_error = [&](const std::vector<std::optional<double>>& offsets) {
    double sum = 0;
    for (size_t i = 0; i < offsets.size(); ++i)
      sum += std::pow(Deg(offsets[i]) - truth[i] / kDeg, 2);
    return std::sqrt(sum / double(offsets.size()));
  };
  OffsetModel model = Model(5 * kDeg, 0, 3);
  model.turn_accel_rad_s2 = 30 * kDeg;
  const double quadratic = rms_error(SmoothOffsets(samples, model, false));
  model.turn_accel_huber_sigmas = 1;
  const double robust = rms_error(SmoothOffsets(samples, model, false));
  EXPECT_LT(quadratic, 0.6) << "the odometry alone is 1 deg off per frame";
  EXPECT_LT(robust, 0.6);
}

TEST(FaceHeading, AMarkedJumpIsNotSmoothedOver) {
  std::vector<std::optional<double>> offsets(30, 0.0);
  offsets.resize(60, 5.0);
  std::vector<OffsetSample> samples = Samples(offsets, std::vector<double>(60, 1));
  const auto blended = SmoothOffsets(samples, Model(0.5 * kDeg, 10 * kDeg, 3), false);
  EXPECT_GT(Deg(blended[29]), 0.5) << "unmarked, the smoother blends the two sides";
  samples[30].jumped = true;
  const auto split = SmoothOffsets(samples, Model(0.5 * kDeg, 10 * kDeg, 3), false);
  EXPECT_NEAR(Deg(split[29]), 0, 0.1);
  EXPECT_NEAR(Deg(split[30]), 5, 0.1);
}

TEST(FaceHeading, RobustStepsFollowAnUnmarkedJumpOfTheOdometry) {
  // A body that does not turn; its odometry's turn holds still, jumps by 5 deg at sample 30
  // (unmarked: a young map settling) and holds still again. The faces (noise 2 deg) say the
  // body did not turn: their offsets jump by -5 deg there.
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, 2);
  std::vector<std::optional<double>> offsets;
  for (int i = 0; i < 90; ++i) offsets.push_back((i < 30 ? 0.0 : -5.0) + noise(random));
  std::vector<OffsetSample> samples = Samples(offsets, std::vector<double>(90, 2));
  for (size_t i = 30; i < samples.size(); ++i) samples[i].odometry_yaw_rad = 5 * kDeg;
  OffsetModel model = Model(0.5 * kDeg, 0, 3);
  model.turn_accel_rad_s2 = 100 * kDeg;
  // The heading out (the odometry's turn plus the offset): RMS about the truth, 0.
  auto rms_heading = [&](const std::vector<std::optional<double>>& turns) {
    double sum = 0;
    for (size_t i = 0; i < turns.size(); ++i) {
      sum += std::pow(Deg(turns[i]) + samples[i].odometry_yaw_rad / kDeg, 2);
    }
    return std::sqrt(sum / double(turns.size()));
  };
  const auto quadratic = SmoothOffsets(samples, model, false);
  model.step_huber_sigmas = 3;
  const auto robust = SmoothOffsets(samples, model, false);
  EXPECT_GT(rms_heading(quadratic), 1.0) << "quadratic steps spread the jump over a second";
  EXPECT_LT(rms_heading(robust), 0.4);
  EXPECT_NEAR(Deg(robust[29]), 0, 0.5);
  EXPECT_NEAR(Deg(robust[30]), -5, 0.5);
}

TEST(FaceHeading, TheFirstPoseFollowsTheSmoothTurnOfTheNextOnes) {
  // The odometry's turn is flat; the faces say 3 deg from the second pose on (sigma 1), but the
  // first pose's own faces say -5 deg (sigma 1.5), and the odometry may have jumped after it.
  std::vector<std::optional<double>> offsets = {-5.0};
  std::vector<double> sigmas = {1.5};
  for (int i = 1; i < 60; ++i) offsets.push_back(3.0), sigmas.push_back(1);
  std::vector<OffsetSample> samples = Samples(offsets, sigmas);
  samples[1].jumped = true;
  OffsetModel model = Model(1 * kDeg, 10 * kDeg, 3);
  EXPECT_LT(Deg(SmoothOffsets(samples, model, false)[0]), -2) << "alone, its own faces";
  model.turn_accel_rad_s2 = 100 * kDeg;  // the body's turn rate changes little
  // Within 0.6 deg: its own faces, 8 deg off, still pull half a degree.
  EXPECT_NEAR(Deg(SmoothOffsets(samples, model, false)[0]), 3, 0.6);
}

TEST(FaceHeading, NoOffsetBeforeTheFirstOnlineAndNoneWithout) {
  const auto samples = Samples({std::nullopt, std::nullopt, 4.0, 4.0}, {1, 1, 1, 1});
  const auto online = SmoothOffsets(samples, Model(1 * kDeg, 0, 3), true);
  EXPECT_FALSE(online[0] || online[1]);
  EXPECT_NEAR(Deg(online[2]), 4, 1e-9);
  const auto offline = SmoothOffsets(samples, Model(1 * kDeg, 0, 3), false);
  EXPECT_NEAR(Deg(offline[0]), 4, 1e-9);  // carried back to the start
  const auto none =
      SmoothOffsets(Samples({std::nullopt, std::nullopt}, {1, 1}), Model(kDeg, 0, 3), false);
  EXPECT_FALSE(none[0] || none[1]);
}

TEST(FaceHeading, AnOffsetIsContinuedPastAQuarterTurn) {
  EXPECT_NEAR(NearestQuarter(-40 * kDeg, 40 * kDeg) / kDeg, 50, 1e-9);
  EXPECT_NEAR(NearestQuarter(10 * kDeg, 100 * kDeg) / kDeg, 100, 1e-9);
  EXPECT_NEAR(NearestQuarter(10 * kDeg, 0) / kDeg, 10, 1e-9);
  EXPECT_NEAR(NearestQuarter(44 * kDeg, -44 * kDeg) / kDeg, -46, 1e-9);
}

// An offset series continued sample by sample, as ObjectTrack::OffsetSamples does [deg].
std::vector<double> ContinueSeries(const std::vector<double>& measured_deg) {
  QuarterContinuation continuation;
  std::vector<double> out;
  for (double m : measured_deg) out.push_back(continuation.Continue(WrapQuarter(m * kDeg)) / kDeg);
  return out;
}

TEST(FaceHeading, OneStrayNearAnEighthTurnFlipsNothing) {
  // Faces at -3 deg with one stray measured at -42.5. From the last offset alone (7), the
  // stray would read +47.5 and the -1 after it 89 (nearer 47.5 than -1 is), and so would every
  // later one: a quarter turn the body never made. From the recent median (-3) it reads -42.5.
  const std::vector<double> out = ContinueSeries({-3, -4, 7, -42.5, -1, -2, -3, -1});
  EXPECT_NEAR(out[3], -42.5, 1e-9);
  const std::vector<double> after = {-1, -2, -3, -1};
  for (size_t i = 0; i < after.size(); ++i) EXPECT_NEAR(out[4 + i], after[i], 1e-9) << i;
}

TEST(FaceHeading, ADriftPastAnEighthTurnIsFollowed) {
  // The odometry's turn drifts by 3 deg per sample for 60 samples: 180 deg in all, read
  // through the quarter-turn wrap.
  std::vector<double> measured;
  for (int i = 0; i <= 60; ++i) measured.push_back(3.0 * i);
  const std::vector<double> out = ContinueSeries(measured);
  for (size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], 3.0 * double(i), 1e-9) << i;
}

TEST(FaceHeading, TurnAboutKeepsThePivot) {
  Pose3 pose = Pose3::Identity();
  pose.translation() = Vec3(2, 0, 1);
  const Vec3 pivot(1, 0, 5);
  const Pose3 turned = TurnAbout(pose, kUp, M_PI / 2, pivot);
  EXPECT_LT((turned.translation() - Vec3(1, 1, 1)).norm(), 1e-12);
  EXPECT_LT((turned.linear() - AxisAngle(kUp, M_PI / 2)).norm(), 1e-12);
}

}  // namespace
}  // namespace mmvo
