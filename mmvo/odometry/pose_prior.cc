#include "mmvo/odometry/pose_prior.h"

#include <Eigen/Geometry>
#include <cmath>

namespace mmvo {
namespace {

Mat3 Skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Jl^-1(phi) = I - [phi]x / 2 + (1 / theta^2 - (1 + cos theta) / (2 theta sin theta)) [phi]x^2;
// the bracket tends to 1/12 at small theta.
Mat3 InverseLeftJacobian(const Vec3& phi) {
  const double theta = phi.norm();
  const Mat3 W = Skew(phi);
  const double c =
      theta < 1e-4 ? 1.0 / 12
                   : 1 / (theta * theta) - (1 + std::cos(theta)) / (2 * theta * std::sin(theta));
  return Mat3::Identity() - 0.5 * W + c * W * W;
}

double InverseOrFree(double sigma) { return sigma > 0 ? 1 / sigma : 0; }

}  // namespace

void PriorWeights(const PosePrior& prior, Mat3* rotation_weight, Mat3* position_weight) {
  if (prior.up_cam.isZero()) {
    *rotation_weight = Mat3::Identity() / prior.rotation_sigma_rad;
    *position_weight = Mat3::Identity() / prior.position_sigma_m;
    return;
  }
  const Vec3 up = prior.up_cam.normalized();
  const Mat3 along = up * up.transpose(), across = Mat3::Identity() - along;
  *rotation_weight =
      along * InverseOrFree(prior.rotation_sigma_rad) + across / prior.tilt_sigma_rad;
  *position_weight = along / prior.height_sigma_m + across * InverseOrFree(prior.position_sigma_m);
}

bool PosePriorCost::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const double* x = parameters[0];
  const Eigen::Map<const Vec3> t(x);
  const Quat q(x[6], x[3], x[4], x[5]);
  const Mat3 R = q.normalized().toRotationMatrix();
  const Mat3& R_expected = prior_.cam_from_ref.linear();
  const Eigen::AngleAxisd error(Mat3(R * R_expected.transpose()));
  const Vec3 rotation = error.angle() * error.axis();
  const Vec3 pivot = R * prior_.pivot_ref;
  const Vec3 position = pivot + t - prior_.cam_from_ref * prior_.pivot_ref;
  Mat3 inv_r, inv_p;
  PriorWeights(prior_, &inv_r, &inv_p);
  Eigen::Map<Eigen::Matrix<double, 6, 1>> r(residuals);
  r.head<3>() = inv_r * rotation;
  r.tail<3>() = inv_p * position;
  if (jacobians && jacobians[0]) {
    // Tangent (dt, dw) with R' = Exp(dw) R: Log(Exp(dw) E) = phi + Jl^-1(phi) dw, with the
    // inverse left Jacobian of SO(3); d pivot / dw = -[R p]x; the quaternion's extra column is
    // zero (PoseManifold).
    Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobians[0]);
    J.setZero();
    J.block<3, 3>(0, 3) = inv_r * InverseLeftJacobian(rotation);
    J.block<3, 3>(3, 0) = inv_p;
    J.block<3, 3>(3, 3) = -inv_p * Skew(pivot);
  }
  return true;
}

void AddPosePrior(const PosePrior& prior, double* pose_block, ceres::Problem* problem) {
  problem->AddResidualBlock(new PosePriorCost(prior), new ceres::HuberLoss(prior.huber_sigmas),
                            pose_block);
}

}  // namespace mmvo
