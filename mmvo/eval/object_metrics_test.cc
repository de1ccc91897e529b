// Known-answer cases for the object metrics.
#include "mmvo/eval/object_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmvo {
namespace {

constexpr double kDt = 1.0 / 30;

// A box going round a 2 m circle while spinning, 200 frames, all visible.
Trajectory Box(int frames) {
  Trajectory t;
  for (int i = 0; i < frames; ++i) {
    const double time = i * kDt;
    t.push_back({time, PlanarPose(2 * std::cos(0.3 * time), 2 * std::sin(0.3 * time), 0.5,
                                  0.3 * time + M_PI / 2)});
  }
  return t;
}

std::vector<double> Times(const Trajectory& t) {
  std::vector<double> times;
  for (const auto& p : t) times.push_back(p.time_s);
  return times;
}

TEST(ObjectMetrics, ConstantOffsetOfTheOriginGivesItsSize) {
  const Trajectory gt = Box(200);
  Trajectory est = gt;
  for (auto& p : est) p.pose.translation() += Vec3(0.1, 0, 0);
  const ObjectMetrics m = EvaluateObject(gt, est, Times(gt), 25.0);
  EXPECT_NEAR(m.rmse_position_m, 0.1, 1e-12);
  EXPECT_NEAR(m.rmse_rotation_deg, 0, 1e-5);
  EXPECT_NEAR(m.motion_error_rotation_deg, 0, 1e-5);
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_FALSE(m.failed);
}

TEST(ObjectMetrics, ArbitraryConstantBodyFrameRotationGivesZeroRotationAndMotionError) {
  const Trajectory gt = Box(200);
  Trajectory est = gt;
  const Pose3 body = MakePose(AxisAngle(Vec3(1, 2, 3), 1.1), Vec3::Zero());
  for (auto& p : est) p.pose = p.pose * body;  // same origin, other axes
  const ObjectMetrics m = EvaluateObject(gt, est, Times(gt), 25.0);
  EXPECT_NEAR(m.rmse_position_m, 0, 1e-12);
  EXPECT_NEAR(m.rmse_rotation_deg, 0, 1e-5);
  EXPECT_NEAR(m.motion_error_position_m, 0, 1e-9);
  EXPECT_NEAR(m.motion_error_rotation_deg, 0, 1e-5);
}

TEST(ObjectMetrics, BodyFrameOffsetLeavesTheMotionErrorAtZero) {
  const Trajectory gt = Box(200);
  Trajectory est = gt;
  const Pose3 body = MakePose(AxisAngle(Vec3(0, 0, 1), 0.4), Vec3(0.2, -0.1, 0.3));
  for (auto& p : est) p.pose = p.pose * body;  // origin on the box's surface, other axes
  const ObjectMetrics m = EvaluateObject(gt, est, Times(gt), 25.0);
  EXPECT_NEAR(m.rmse_position_m, std::sqrt(0.2 * 0.2 + 0.1 * 0.1 + 0.3 * 0.3), 1e-9);
  EXPECT_NEAR(m.motion_error_position_m, 0, 1e-9);
  EXPECT_NEAR(m.motion_error_rotation_deg, 0, 1e-5);
  EXPECT_NEAR(m.rmse_position_offset_m, 0, 1e-9) << "a constant body-frame offset is found";
  // est = gt * body, so the box centre is est * body^-1 (0 0 0).
  EXPECT_LT((m.best_offset_m - body.inverse().translation()).norm(), 1e-9);
}

TEST(ObjectMetrics, OffsetErrorKeepsWhatNoBodyOffsetExplains) {
  // A constant world-frame offset a: on a spinning box no body point follows it. With b the
  // mean of R^T a over the frames, the best offset leaves mean |R b - a|^2 = |a|^2 - |b|^2.
  const Trajectory gt = Box(200);
  Trajectory est = gt;
  for (auto& p : est) p.pose.translation() += Vec3(0.1, 0, 0);
  const ObjectMetrics m = EvaluateObject(gt, est, Times(gt), 25.0);
  EXPECT_NEAR(m.rmse_position_m, 0.1, 1e-12);
  // The box turns 0.3 rad/s for 200 frames at 30 Hz, about 2 rad, so |b| = 0.1 sin(1) / 1 up
  // to the sampling: the RMSE is 0.1 sqrt(1 - sin(1)^2).
  EXPECT_NEAR(m.rmse_position_offset_m, 0.1 * std::sqrt(1 - std::pow(std::sin(1.0), 2)), 2e-4);
}

TEST(ObjectMetrics, CoverageCountsOnlyVisibleFrames) {
  const Trajectory gt = Box(200);
  Trajectory est(gt.begin() + 50, gt.end());  // detected from frame 50 on
  std::vector<double> visible;
  for (int i = 40; i < 200; ++i) visible.push_back(gt[i].time_s);  // visible from frame 40
  const ObjectMetrics m = EvaluateObject(gt, est, visible, 25.0);
  EXPECT_NEAR(m.coverage, 150.0 / 160, 1e-12);
  EXPECT_DOUBLE_EQ(m.coverage_after_detection, 1.0);
  EXPECT_FALSE(m.failed);
  visible.clear();
  for (int i = 0; i < 200; ++i) visible.push_back(gt[i].time_s);
  EXPECT_TRUE(EvaluateObject(gt, est, visible, 25.0).failed) << "75 % coverage is FAILED";
}

}  // namespace
}  // namespace mmvo
