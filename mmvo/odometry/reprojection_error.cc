#include "mmvo/odometry/reprojection_error.h"

#include <cmath>
#include <limits>

namespace mmvo {

PoseParameters ToParameters(const Pose3& cam_from_ref) {
  const Eigen::AngleAxisd rotation(cam_from_ref.rotation());
  const Vec3 angle_axis = rotation.axis() * rotation.angle();
  const Vec3 t = cam_from_ref.translation();
  return {angle_axis.x(), angle_axis.y(), angle_axis.z(), t.x(), t.y(), t.z()};
}

Pose3 FromParameters(const PoseParameters& p) {
  Pose3 pose = Pose3::Identity();
  const Vec3 angle_axis(p[0], p[1], p[2]);
  const double angle = angle_axis.norm();
  if (angle > 0) pose.linear() = Eigen::AngleAxisd(angle, angle_axis / angle).toRotationMatrix();
  pose.translation() = Vec3(p[3], p[4], p[5]);
  return pose;
}

double ObservationChi2(const StereoRig& rig, const Measurement& m, double sigma_px,
                       const Pose3& cam_from_ref, const Vec3& point_ref) {
  const PoseParameters pose = ToParameters(cam_from_ref);
  double residual[3] = {0, 0, 0};
  bool ok;
  if (m.u_right >= 0) {
    ok = ReprojectionError<3>(rig, m, sigma_px)(pose.data(), point_ref.data(), residual);
  } else {
    ok = ReprojectionError<2>(rig, m, sigma_px)(pose.data(), point_ref.data(), residual);
  }
  if (!ok) return std::numeric_limits<double>::infinity();
  return residual[0] * residual[0] + residual[1] * residual[1] + residual[2] * residual[2];
}

}  // namespace mmvo
