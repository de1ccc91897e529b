#include "mmvo/odometry/reprojection_error.h"

#include <cmath>
#include <limits>

namespace mmvo {
namespace {

Eigen::Quaterniond RotationOf(const double* pose) {
  return Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]);
}

// Exp of a rotation vector as a unit quaternion (first order below 1e-12 rad).
Eigen::Quaterniond Exp(const Vec3& w) {
  const double angle = w.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
}

Mat3 Skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

PoseParameters ToParameters(const Pose3& cam_from_ref) {
  const Vec3 t = cam_from_ref.translation();
  const Eigen::Quaterniond q(cam_from_ref.rotation());
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

Pose3 FromParameters(const PoseParameters& p) {
  Pose3 pose = Pose3::Identity();
  pose.linear() = RotationOf(p.data()).normalized().toRotationMatrix();
  pose.translation() = Vec3(p[0], p[1], p[2]);
  return pose;
}

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  for (int i = 0; i < 3; ++i) x_plus_delta[i] = x[i] + delta[i];
  const Eigen::Quaterniond q =
      (Exp(Vec3(delta[3], delta[4], delta[5])) * RotationOf(x)).normalized();
  x_plus_delta[3] = q.x(), x_plus_delta[4] = q.y(), x_plus_delta[5] = q.z();
  x_plus_delta[6] = q.w();
  return true;
}

bool PoseManifold::PlusJacobian(const double* /*x*/, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> j(jacobian);
  j.setZero();
  j.topRows<6>().setIdentity();
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  for (int i = 0; i < 3; ++i) y_minus_x[i] = y[i] - x[i];
  const Eigen::AngleAxisd difference(RotationOf(y) * RotationOf(x).conjugate());
  const Vec3 w = difference.axis() * difference.angle();
  y_minus_x[3] = w.x(), y_minus_x[4] = w.y(), y_minus_x[5] = w.z();
  return true;
}

bool PoseManifold::MinusJacobian(const double* /*x*/, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> j(jacobian);
  j.setZero();
  j.leftCols<6>().setIdentity();
  return true;
}

template <int N>
bool ReprojectionResidual(const StereoRig& rig, const Measurement& m, double inv_sigma,
                          const Mat3& rotation, const Vec3& translation, const Vec3& point_ref,
                          Eigen::Matrix<double, N, 1>* residual,
                          Eigen::Matrix<double, N, 6>* d_pose,
                          Eigen::Matrix<double, N, 3>* d_point) {
  const Vec3 rotated = rotation * point_ref;
  const Vec3 p = rotated + translation;
  if (p.z() <= 1e-6) return false;  // behind the camera: let the solver step back
  const PinholeCamera& k = rig.left;
  const double inv_z = 1.0 / p.z();
  const double u = k.fx * p.x() * inv_z + k.cx;
  (*residual)(0) = (u - m.pixel.x()) * inv_sigma;
  (*residual)(1) = (k.fy * p.y() * inv_z + k.cy - m.pixel.y()) * inv_sigma;
  const double fx_baseline = k.fx * rig.baseline_m;
  if constexpr (N == 3) (*residual)(2) = (u - fx_baseline * inv_z - m.u_right) * inv_sigma;
  if (!d_pose && !d_point) return true;
  // d residual / d p (the point in the camera), scaled by 1 / sigma.
  Eigen::Matrix<double, N, 3> d_p;
  const double inv_z2 = inv_z * inv_z;
  d_p.row(0) << k.fx * inv_z, 0, -k.fx * p.x() * inv_z2;
  d_p.row(1) << 0, k.fy * inv_z, -k.fy * p.y() * inv_z2;
  if constexpr (N == 3) d_p.row(2) << k.fx * inv_z, 0, -(k.fx * p.x() - fx_baseline) * inv_z2;
  d_p *= inv_sigma;
  if (d_pose) {
    // p = Exp(dw) R x + t + dt: dp/ddt = I, dp/ddw = -[R x]_x.
    d_pose->template leftCols<3>() = d_p;
    d_pose->template rightCols<3>() = -d_p * Skew(rotated);
  }
  if (d_point) *d_point = d_p * rotation;
  return true;
}

template <int N>
bool ReprojectionCost<N>::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  const double* pose = parameters[0];
  const Mat3 rotation = RotationOf(pose).toRotationMatrix();
  Eigen::Matrix<double, N, 1> residual;
  Eigen::Matrix<double, N, 6> d_pose;
  Eigen::Matrix<double, N, 3> d_point;
  const bool want_pose = jacobians && jacobians[0], want_point = jacobians && jacobians[1];
  if (!ReprojectionResidual<N>(rig_, measurement_, inv_sigma_, rotation,
                               Vec3(pose[0], pose[1], pose[2]), Vec3(parameters[1]), &residual,
                               want_pose ? &d_pose : nullptr, want_point ? &d_point : nullptr)) {
    return false;
  }
  for (int r = 0; r < N; ++r) residuals[r] = residual(r);
  if (want_pose) {
    Eigen::Map<Eigen::Matrix<double, N, 7, Eigen::RowMajor>> j(jacobians[0]);
    j.template leftCols<6>() = d_pose;
    j.col(6).setZero();
  }
  if (want_point) {
    Eigen::Map<Eigen::Matrix<double, N, 3, Eigen::RowMajor>> j(jacobians[1]);
    j = d_point;
  }
  return true;
}

template bool ReprojectionResidual<2>(const StereoRig&, const Measurement&, double, const Mat3&,
                                      const Vec3&, const Vec3&, Eigen::Matrix<double, 2, 1>*,
                                      Eigen::Matrix<double, 2, 6>*, Eigen::Matrix<double, 2, 3>*);
template bool ReprojectionResidual<3>(const StereoRig&, const Measurement&, double, const Mat3&,
                                      const Vec3&, const Vec3&, Eigen::Matrix<double, 3, 1>*,
                                      Eigen::Matrix<double, 3, 6>*, Eigen::Matrix<double, 3, 3>*);
template class ReprojectionCost<2>;
template class ReprojectionCost<3>;

double ObservationChi2(const StereoRig& rig, const Measurement& m, double sigma_px,
                       const Pose3& cam_from_ref, const Vec3& point_ref) {
  const PoseParameters pose = ToParameters(cam_from_ref);
  const double* parameters[2] = {pose.data(), point_ref.data()};
  double residual[3] = {0, 0, 0};
  bool ok;
  if (m.u_right >= 0) {
    ok = ReprojectionCost<3>(rig, m, sigma_px).Evaluate(parameters, residual, nullptr);
  } else {
    ok = ReprojectionCost<2>(rig, m, sigma_px).Evaluate(parameters, residual, nullptr);
  }
  if (!ok) return std::numeric_limits<double>::infinity();
  return residual[0] * residual[0] + residual[1] * residual[1] + residual[2] * residual[2];
}

}  // namespace mmvo
