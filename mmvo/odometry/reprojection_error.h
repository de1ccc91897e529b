// Stereo and monocular reprojection residuals for Ceres, in units of the pixel sigma. A camera
// pose is six numbers: the angle-axis rotation and the translation of cam_from_ref, so a point
// p in the reference frame of the tracked rigid body lands at R p + t in the left camera.
#pragma once

#include <ceres/rotation.h>

#include <array>

#include "mmvo/geometry/camera.h"

namespace mmvo {

using PoseParameters = std::array<double, 6>;  // angle-axis (3) then translation (3) [m]

PoseParameters ToParameters(const Pose3& cam_from_ref);
Pose3 FromParameters(const PoseParameters& parameters);

// The measured (u, v) and, for N = 3, right u of one observation [px].
struct Measurement {
  Vec2 pixel;
  double u_right = -1;
};

// Residuals (u, v[, u_right]) of `point_ref` seen from `pose`, minus the measurement, / sigma.
template <int N>
struct ReprojectionError {
  static_assert(N == 2 || N == 3, "mono (u, v) or stereo (u, v, u_right)");
  ReprojectionError(const StereoRig& rig, const Measurement& m, double sigma_px)
      : fx(rig.left.fx),
        fy(rig.left.fy),
        cx(rig.left.cx),
        cy(rig.left.cy),
        fx_baseline(rig.left.fx * rig.baseline_m),
        measured{m.pixel.x(), m.pixel.y(), m.u_right},
        inv_sigma(1.0 / sigma_px) {}

  template <typename T>
  bool operator()(const T* pose, const T* point_ref, T* residual) const {
    T p[3];
    ceres::AngleAxisRotatePoint(pose, point_ref, p);
    p[0] += pose[3], p[1] += pose[4], p[2] += pose[5];
    if (p[2] <= T(1e-6)) return false;  // behind the camera: let the solver step back
    const T inv_z = T(1.0) / p[2];
    const T u = fx * p[0] * inv_z + cx;
    residual[0] = (u - measured[0]) * inv_sigma;
    residual[1] = (fy * p[1] * inv_z + cy - measured[1]) * inv_sigma;
    if constexpr (N == 3) residual[2] = (u - fx_baseline * inv_z - measured[2]) * inv_sigma;
    return true;
  }

  double fx, fy, cx, cy, fx_baseline;
  std::array<double, 3> measured;
  double inv_sigma;
};

// The same with the point held fixed (motion-only bundle adjustment).
template <int N>
struct PoseOnlyError {
  PoseOnlyError(const StereoRig& rig, const Measurement& m, double sigma_px, const Vec3& point)
      : error(rig, m, sigma_px), point_ref(point) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T p[3] = {T(point_ref.x()), T(point_ref.y()), T(point_ref.z())};
    return error(pose, p, residual);
  }
  ReprojectionError<N> error;
  Vec3 point_ref;
};

// Squared normalised residual (chi-square value) of one observation; infinite behind the camera.
double ObservationChi2(const StereoRig& rig, const Measurement& m, double sigma_px,
                       const Pose3& cam_from_ref, const Vec3& point_ref);

}  // namespace mmvo
