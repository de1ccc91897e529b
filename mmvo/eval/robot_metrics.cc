#include "mmvo/eval/robot_metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mmvo/eval/error_stats.h"

namespace mmvo {
namespace {

using eval_internal::AppendError;
using eval_internal::kRadToDeg;
using eval_internal::Rms;

// Position and rotation errors of the matched pairs (world_from_cam0 of the truth, and of the
// estimate in its own world) after mapping the estimate into the world.
void PoseErrors(const std::vector<Pose3>& truth, const std::vector<Pose3>& estimate,
                const Pose3& world_from_estimate_world, std::vector<double>& position,
                std::vector<double>& angle) {
  for (size_t i = 0; i < truth.size(); ++i) {
    const Pose3 aligned = world_from_estimate_world * estimate[i];
    position.push_back((truth[i].translation() - aligned.translation()).norm());
    angle.push_back(RotationAngle(truth[i].linear().transpose() * aligned.linear()) * kRadToDeg);
  }
}

// world_from_estimate_world: the rigid transform that best maps the estimated positions onto
// the true ones (the first pose's alignment below three poses).
Pose3 UmeyamaAlignment(const std::vector<Pose3>& truth, const std::vector<Pose3>& estimate) {
  if (truth.size() < 3) return truth.front() * estimate.front().inverse();
  Eigen::Matrix3Xd from(3, estimate.size()), to(3, truth.size());
  for (size_t i = 0; i < truth.size(); ++i) {
    from.col(i) = estimate[i].translation();
    to.col(i) = truth[i].translation();
  }
  Pose3 world_from_estimate_world = Pose3::Identity();
  world_from_estimate_world.matrix() = Eigen::umeyama(from, to, /*with_scaling=*/false);
  return world_from_estimate_world;
}

void RelativeErrors(const std::vector<Pose3>& truth, const std::vector<Pose3>& estimate,
                    TrajectoryMetrics& m) {
  std::vector<double> position, angle;
  for (size_t i = 0; i + 1 < truth.size(); ++i) {
    // cam0 at frame i from cam0 at frame i + 1, true and estimated.
    const Pose3 truth_this_from_next = truth[i].inverse() * truth[i + 1];
    const Pose3 estimate_this_from_next = estimate[i].inverse() * estimate[i + 1];
    AppendError(truth_this_from_next.inverse() * estimate_this_from_next, position, angle);
  }
  m.rpe_position_m = Rms(position);
  m.rpe_rotation_deg = Rms(angle);
}

}  // namespace

std::string MatchOptions::Check() const {
  return max_time_difference_s >= 0 ? "" : "max_time_difference_s must be >= 0";
}

std::vector<std::pair<size_t, size_t>> MatchByTime(const Trajectory& truth,
                                                   const Trajectory& estimate,
                                                   const MatchOptions& options) {
  std::vector<std::pair<size_t, size_t>> pairs;
  size_t j = 0;
  for (size_t i = 0; i < truth.size() && !estimate.empty(); ++i) {
    const double t = truth[i].time_s;
    while (j + 1 < estimate.size() &&
           std::abs(estimate[j + 1].time_s - t) <= std::abs(estimate[j].time_s - t)) {
      ++j;
    }
    if (std::abs(estimate[j].time_s - t) <= options.max_time_difference_s) pairs.emplace_back(i, j);
  }
  return pairs;
}

ErrorSeries PositionErrorSeries(const Trajectory& truth, const Trajectory& estimate,
                                bool align_origin, const MatchOptions& options) {
  ErrorSeries series;
  const auto pairs = MatchByTime(truth, estimate, options);
  if (pairs.empty()) return series;
  const Pose3 world_from_estimate_world =
      align_origin ? Pose3(truth[pairs[0].first].pose * estimate[pairs[0].second].pose.inverse())
                   : Pose3::Identity();
  for (const auto& [i, j] : pairs) {
    series.time_s.push_back(truth[i].time_s);
    series.error_m.push_back(
        (truth[i].pose.translation() - (world_from_estimate_world * estimate[j].pose).translation())
            .norm());
  }
  return series;
}

TrajectoryMetrics EvaluateTrajectory(const Trajectory& truth, const Trajectory& estimate,
                                     const MatchOptions& options) {
  TrajectoryMetrics m;
  const auto pairs = MatchByTime(truth, estimate, options);
  m.matched = int(pairs.size());
  m.coverage = truth.empty() ? 0 : double(pairs.size()) / truth.size();
  if (pairs.empty()) {
    m.failed = true;
    return m;
  }
  std::vector<Pose3> gt, est;
  for (const auto& [i, j] : pairs) gt.push_back(truth[i].pose), est.push_back(estimate[j].pose);
  for (size_t k = 1; k < gt.size(); ++k) {
    m.distance_m += (gt[k].translation() - gt[k - 1].translation()).norm();
  }
  std::vector<double> position, angle;
  PoseErrors(gt, est, gt.front() * est.front().inverse(), position, angle);
  m.rmse_position_m = Rms(position);
  m.rmse_rotation_deg = Rms(angle);
  m.drift_percent = m.distance_m > 0 ? 100.0 * position.back() / m.distance_m : 0;
  std::vector<double> ate_position, ate_angle;
  PoseErrors(gt, est, UmeyamaAlignment(gt, est), ate_position, ate_angle);
  m.ate_se3_m = Rms(ate_position);
  RelativeErrors(gt, est, m);
  m.failed = eval_internal::Failed(m.coverage, m.rmse_position_m, m.distance_m);
  return m;
}

}  // namespace mmvo
