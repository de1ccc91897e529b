#include "mmvo/eval/object_metrics.h"

#include <cmath>

#include "mmvo/eval/error_stats.h"

namespace mmvo {
namespace {

using eval_internal::AppendError;
using eval_internal::kRadToDeg;
using eval_internal::Rms;

// Ground-truth poses at the visible times (nearest in time within the tolerance).
Trajectory VisibleTruth(const Trajectory& truth, const std::vector<double>& visible_times_s,
                        const MatchOptions& options) {
  Trajectory visible;
  for (double t : visible_times_s) visible.push_back({t, Pose3::Identity()});
  Trajectory out;
  for (const auto& [v, g] : MatchByTime(visible, truth, options)) out.push_back(truth[g]);
  return out;
}

void MotionErrors(const std::vector<Pose3>& gt, const std::vector<Pose3>& est, ObjectMetrics& m) {
  std::vector<double> position, angle;
  for (size_t i = 0; i + 1 < gt.size(); ++i) {
    // H = X(i+1) X(i)^-1, the world-frame motion: maps a point of the body at frame i (world
    // coordinates) to where it is at frame i + 1.
    const Pose3 truth_next_from_this = gt[i + 1] * gt[i].inverse();
    const Pose3 estimate_next_from_this = est[i + 1] * est[i].inverse();
    AppendError(truth_next_from_this.inverse() * estimate_next_from_this, position, angle);
  }
  m.motion_error_position_m = Rms(position);
  m.motion_error_rotation_deg = Rms(angle);
}

// The offset d in the estimate's body frame minimising sum ||t_gt - (t_est + R_est d)||^2:
// d = (sum R^T R)^-1 sum R^T (t_gt - t_est) = mean of R^T (t_gt - t_est), as R^T R = I.
void OffsetError(const std::vector<Pose3>& gt, const std::vector<Pose3>& est, ObjectMetrics& m) {
  Vec3 sum = Vec3::Zero();
  for (size_t k = 0; k < gt.size(); ++k) {
    sum += est[k].linear().transpose() * (gt[k].translation() - est[k].translation());
  }
  m.best_offset_m = sum / double(gt.size());
  std::vector<double> position;
  for (size_t k = 0; k < gt.size(); ++k) {
    position.push_back((gt[k].translation() - est[k] * m.best_offset_m).norm());
  }
  m.rmse_position_offset_m = Rms(position);
}

}  // namespace

ObjectMetrics EvaluateObject(const Trajectory& truth, const Trajectory& estimate,
                             const std::vector<double>& visible_times_s, double sequence_distance_m,
                             const MatchOptions& options) {
  ObjectMetrics m;
  const Trajectory visible = VisibleTruth(truth, visible_times_s, options);
  const auto pairs = MatchByTime(visible, estimate, options);
  m.matched = int(pairs.size());
  m.coverage = visible.empty() ? 0 : double(pairs.size()) / visible.size();
  if (pairs.empty()) {
    m.failed = true;
    return m;
  }
  // Pairs come in time order: the first one is the first matched estimate.
  m.coverage_after_detection = double(pairs.size()) / (visible.size() - pairs.front().first);
  std::vector<Pose3> gt, est;
  for (const auto& [i, j] : pairs) gt.push_back(visible[i].pose), est.push_back(estimate[j].pose);
  // The estimate's body axes against the box's, at the first matched frame.
  const Mat3 estimate_object_from_object = est.front().linear().transpose() * gt.front().linear();
  std::vector<double> position, angle;
  for (size_t k = 0; k < gt.size(); ++k) {
    position.push_back((gt[k].translation() - est[k].translation()).norm());
    const Mat3 error = gt[k].linear().transpose() * est[k].linear() * estimate_object_from_object;
    angle.push_back(RotationAngle(error) * kRadToDeg);
  }
  m.rmse_position_m = Rms(position);
  m.rmse_rotation_deg = Rms(angle);
  MotionErrors(gt, est, m);
  OffsetError(gt, est, m);
  m.failed = eval_internal::Failed(m.coverage, m.rmse_position_m, sequence_distance_m);
  return m;
}

}  // namespace mmvo
