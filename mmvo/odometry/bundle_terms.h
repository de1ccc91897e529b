// The pieces both of our bundle adjustments (schur_bundle.h, pose_bundle.h) share: a pose's
// tangent step, Ceres' diagonal damping, and the pose prior's normal equations.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>

#include "mmvo/odometry/levenberg_marquardt.h"
#include "mmvo/odometry/pose_prior.h"
#include "mmvo/odometry/reprojection_error.h"

namespace mmvo {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// The floor of the damped diagonal (Ceres' min_lm_diagonal).
constexpr double kMinLmDiagonal = 1e-6;

// H + mu diag(H), the diagonal floored at kMinLmDiagonal.
template <int D>
Eigen::Matrix<double, D, D> Damped(const Eigen::Matrix<double, D, D>& h, double mu) {
  Eigen::Matrix<double, D, D> damped = h;
  for (int d = 0; d < D; ++d) damped(d, d) += mu * std::max(h(d, d), kMinLmDiagonal);
  return damped;
}

// step' (mu diag H) step - g' step: twice the quadratic model's decrease along the step.
template <int D>
void AddModelDecrease(const Eigen::Matrix<double, D, D>& h, const Eigen::Matrix<double, D, 1>& g,
                      const Eigen::Matrix<double, D, 1>& step, double mu, double* decrease) {
  for (int d = 0; d < D; ++d)
    *decrease += mu * std::max(h(d, d), kMinLmDiagonal) * step(d) * step(d);
  *decrease -= g.dot(step);
}

// t' = t + dt, R' = Exp(dw) R (PoseManifold's update) for a step (dt, dw).
inline void StepPose(const Vec6& step, Mat3* rotation, Vec3* translation) {
  *translation += step.head<3>();
  const Vec3 w = step.tail<3>();
  const double angle = w.norm();
  if (angle > 0) *rotation = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() * *rotation;
}

// Half the prior's robustified square at the pose (rotation, translation: cam_from_ref); with
// `hessian` and `gradient` its normal equations are added to them.
inline double AddPriorTerm(const PosePrior& prior, const Mat3& rotation, const Vec3& translation,
                           Mat6* hessian, Vec6* gradient) {
  const PoseParameters pose = ToParameters(MakePose(rotation, translation));
  const double* parameters[1] = {pose.data()};
  Vec6 r;
  Eigen::Matrix<double, 6, 7, Eigen::RowMajor> jacobian;
  double* jacobians[1] = {jacobian.data()};
  PosePriorCost(prior).Evaluate(parameters, r.data(), hessian ? jacobians : nullptr);
  const HuberWeight robust = Huber(r.squaredNorm(), prior.huber_sigmas * prior.huber_sigmas);
  if (hessian) {
    const Mat6 d_pose = jacobian.leftCols<6>();
    hessian->noalias() += robust.weight * d_pose.transpose() * d_pose;
    gradient->noalias() += robust.weight * d_pose.transpose() * r;
  }
  return 0.5 * robust.rho;
}

}  // namespace mmvo
