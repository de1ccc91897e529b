// Stereo and monocular reprojection residuals for Ceres, in units of the pixel sigma, with
// analytic Jacobians. A camera pose is one block of seven numbers: the translation and the
// unit quaternion (x, y, z, w) of cam_from_ref, so a point p of the tracked rigid body's
// reference frame lands at R p + t in the left camera. PoseManifold updates it on the left,
// t' = t + dt, R' = Exp(dw) R; the cost functions give their Jacobians in that tangent space.
#pragma once

#include <ceres/ceres.h>

#include <array>

#include "mmvo/geometry/camera.h"

namespace mmvo {

using PoseParameters = std::array<double, 7>;  // translation [m] (3), quaternion x y z w (4)

PoseParameters ToParameters(const Pose3& cam_from_ref);
Pose3 FromParameters(const PoseParameters& parameters);

// The tangent space of a pose block: (dt, dw), 6 numbers. PlusJacobian is [I6; 0] by
// construction: the cost functions below return their tangent-space Jacobian in the first six
// columns of the ambient one (the last column zero), as VINS-Mono and OKVIS do.
class PoseManifold : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

// The measured (u, v) and, for stereo, right u of one observation [px].
struct Measurement {
  Vec2 pixel;
  double u_right = -1;  // negative: monocular
};

// The residual below for a pose given as its rotation and translation (cam_from_ref), with its
// Jacobians (each optional) in the pose's tangent space (dt, dw) and in the point. False when
// the point lies behind the camera (nothing written then).
template <int N>
bool ReprojectionResidual(const StereoRig& rig, const Measurement& m, double inv_sigma,
                          const Mat3& rotation, const Vec3& translation, const Vec3& point_ref,
                          Eigen::Matrix<double, N, 1>* residual,
                          Eigen::Matrix<double, N, 6>* d_pose,
                          Eigen::Matrix<double, N, 3>* d_point);

// Residual (u, v[, u_right]) minus the measurement, over sigma, of a point seen from a pose.
template <int N>
class ReprojectionCost : public ceres::SizedCostFunction<N, 7, 3> {
 public:
  static_assert(N == 2 || N == 3, "mono (u, v) or stereo (u, v, u_right)");
  ReprojectionCost(const StereoRig& rig, const Measurement& m, double sigma_px)
      : rig_(rig), measurement_(m), inv_sigma_(1.0 / sigma_px) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  StereoRig rig_;
  Measurement measurement_;
  double inv_sigma_;
};

// The same with the point held fixed (motion-only bundle adjustment).
template <int N>
class PoseOnlyCost : public ceres::SizedCostFunction<N, 7> {
 public:
  PoseOnlyCost(const StereoRig& rig, const Measurement& m, double sigma_px, const Vec3& point)
      : full_(rig, m, sigma_px), point_ref_(point) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* both[2] = {parameters[0], point_ref_.data()};
    double* pose_jacobian[2] = {jacobians ? jacobians[0] : nullptr, nullptr};
    return full_.Evaluate(both, residuals, jacobians ? pose_jacobian : nullptr);
  }

 private:
  ReprojectionCost<N> full_;
  Vec3 point_ref_;
};

// Squared normalised residual (chi-square value) of one observation; infinite behind the camera.
double ObservationChi2(const StereoRig& rig, const Measurement& m, double sigma_px,
                       const Pose3& cam_from_ref, const Vec3& point_ref);

}  // namespace mmvo
