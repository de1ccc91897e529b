// Known-answer cases for the trajectory metrics.
#include "mmvo/eval/robot_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmvo {
namespace {

constexpr double kDt = 1.0 / 30;

// A curved ground-truth path: a circle of radius 5 m driven at 0.5 m/s, heading along it.
Trajectory Circle(int frames) {
  Trajectory t;
  for (int i = 0; i < frames; ++i) {
    const double time = i * kDt, angle = 0.1 * time;
    t.push_back({time, PlanarPose(5 * std::sin(angle), 5 * (1 - std::cos(angle)), 0.4, angle)});
  }
  return t;
}

TEST(TrajectoryMetrics, IdenticalTrajectoriesHaveZeroError) {
  const Trajectory gt = Circle(300);
  const TrajectoryMetrics m = EvaluateTrajectory(gt, gt);
  EXPECT_NEAR(m.rmse_position_m, 0, 1e-12);
  EXPECT_NEAR(m.rmse_rotation_deg, 0, 1e-5);
  EXPECT_NEAR(m.ate_se3_m, 0, 1e-9);
  EXPECT_NEAR(m.rpe_position_m, 0, 1e-12);
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_FALSE(m.failed);
  EXPECT_NEAR(m.distance_m, 0.5 * 299 * kDt, 1e-3);  // arc length, chords of a 5 m circle
}

TEST(TrajectoryMetrics, RigidTransformOfTheWholeEstimateIsAlignedAway) {
  const Trajectory gt = Circle(300);
  Trajectory est = gt;
  const Pose3 offset = MakePose(AxisAngle(Vec3(0.2, 0.3, 1), 0.7), Vec3(3, -2, 1));
  for (auto& p : est) p.pose = offset * p.pose;
  const TrajectoryMetrics m = EvaluateTrajectory(gt, est);
  EXPECT_NEAR(m.rmse_position_m, 0, 1e-9);
  EXPECT_NEAR(m.rmse_rotation_deg, 0, 1e-5);
  EXPECT_NEAR(m.ate_se3_m, 0, 1e-9);
}

TEST(TrajectoryMetrics, OffsetAfterTheFirstFrameGivesItsSize) {
  const int n = 300;
  const Trajectory gt = Circle(n);
  Trajectory est = gt;
  for (int i = 1; i < n; ++i) est[i].pose.translation() += Vec3(0.1, 0, 0);
  const TrajectoryMetrics m = EvaluateTrajectory(gt, est);
  // The first pose is exact, so origin alignment leaves the 0.1 m on every later frame.
  EXPECT_NEAR(m.rmse_position_m, 0.1 * std::sqrt(double(n - 1) / n), 1e-12);
  EXPECT_NEAR(m.drift_percent, 100 * 0.1 / m.distance_m, 1e-9);
  // Best rigid alignment shifts by the mean offset: residual 0.1 sqrt(n - 1) / n.
  EXPECT_NEAR(m.ate_se3_m, 0.1 * std::sqrt(double(n - 1)) / n, 2e-4);
  // Only the step from frame 0 to 1 carries a relative error of 0.1 m.
  EXPECT_NEAR(m.rpe_position_m, 0.1 / std::sqrt(double(n - 1)), 1e-9);
}

TEST(TrajectoryMetrics, YawDriftOfKnownRate) {
  // A straight path along x at 0.5 m/s; the estimate's heading drifts at 1 deg/s while its
  // positions stay exact.
  const int n = 301;
  const double rate = 1.0 * M_PI / 180;
  Trajectory gt, est;
  for (int i = 0; i < n; ++i) {
    const double t = i * kDt;
    gt.push_back({t, PlanarPose(0.5 * t, 0, 0, 0)});
    est.push_back({t, PlanarPose(0.5 * t, 0, 0, rate * t)});
  }
  const TrajectoryMetrics m = EvaluateTrajectory(gt, est);
  double sum_angle2 = 0, sum_rpe2 = 0;
  for (int i = 0; i < n; ++i) sum_angle2 += std::pow(rate * i * kDt * 180 / M_PI, 2);
  for (int i = 0; i + 1 < n; ++i) {
    sum_rpe2 += std::pow(0.5 * kDt * 2 * std::sin(rate * i * kDt / 2), 2);
  }
  EXPECT_NEAR(m.rmse_position_m, 0, 1e-12);
  EXPECT_NEAR(m.rmse_rotation_deg, std::sqrt(sum_angle2 / n), 1e-6);
  EXPECT_NEAR(m.rpe_rotation_deg, rate * kDt * 180 / M_PI, 1e-6);
  EXPECT_NEAR(m.rpe_position_m, std::sqrt(sum_rpe2 / (n - 1)), 1e-9);
}

TEST(TrajectoryMetrics, CoverageAndTheFailedRule) {
  const Trajectory gt = Circle(300);
  Trajectory sparse;
  for (size_t i = 0; i < gt.size(); ++i) {
    if (i % 3 != 2) sparse.push_back(gt[i]);
  }
  const TrajectoryMetrics m = EvaluateTrajectory(gt, sparse);
  EXPECT_NEAR(m.coverage, 200.0 / 300, 1e-12);
  EXPECT_TRUE(m.failed) << "coverage below 90 % is FAILED";
  Trajectory drifting = gt;
  for (size_t i = 1; i < gt.size(); ++i) drifting[i].pose.translation() += Vec3(0, 0, 0.3);
  EXPECT_TRUE(EvaluateTrajectory(gt, drifting).failed) << "0.3 m error over 5 m is FAILED";
  EXPECT_TRUE(EvaluateTrajectory(gt, {}).failed);
}

TEST(MatchByTime, ToleranceAndNearestNeighbour) {
  const Trajectory gt = Circle(10);
  Trajectory est = gt;
  for (auto& p : est) p.time_s += 0.005;
  EXPECT_EQ(MatchByTime(gt, est, {}).size(), 10u);
  for (auto& p : est) p.time_s += 0.015;  // now 20 ms late: beyond evo's 10 ms default
  EXPECT_EQ(MatchByTime(gt, est, {}).size(), 0u);
  EXPECT_NE(MatchOptions{-1}.Check(), "");
}

}  // namespace
}  // namespace mmvo
