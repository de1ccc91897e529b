#include "mmvo/geometry/pose.h"

#include <cmath>

namespace mmvo {

Pose3 MakePose(const Mat3& rotation, const Vec3& translation) {
  Pose3 pose = Pose3::Identity();
  pose.linear() = rotation;
  pose.translation() = translation;
  return pose;
}

Pose3 MakePose(const Quat& rotation, const Vec3& translation) {
  return MakePose(rotation.normalized().toRotationMatrix(), translation);
}

Pose3 PlanarPose(double x, double y, double z, double yaw_rad) {
  return MakePose(AxisAngle(Vec3::UnitZ(), yaw_rad), Vec3(x, y, z));
}

Mat3 AxisAngle(const Vec3& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

Pose3 Interpolate(const Pose3& a, const Pose3& b, double alpha) {
  const Quat qa(a.linear());
  const Quat qb(b.linear());
  const Vec3 t = (1.0 - alpha) * a.translation() + alpha * b.translation();
  return MakePose(qa.slerp(alpha, qb), t);
}

double RotationAngle(const Mat3& rotation) {
  const Vec3 axial(rotation(2, 1) - rotation(1, 2), rotation(0, 2) - rotation(2, 0),
                   rotation(1, 0) - rotation(0, 1));  // 2 sin(angle) * axis
  return std::atan2(0.5 * axial.norm(), 0.5 * (rotation.trace() - 1.0));
}

Mat3 BaseFromOpticalRotation(double pitch_rad) {
  // Columns: the optical axes expressed in the base frame for a level camera.
  Mat3 level;
  level.col(0) = Vec3(0, -1, 0);  // optical x (right) = -base y
  level.col(1) = Vec3(0, 0, -1);  // optical y (down)  = -base z
  level.col(2) = Vec3(1, 0, 0);   // optical z (ahead) = +base x
  // Pitching down is a positive rotation about base y (x forward tips toward -z).
  return AxisAngle(Vec3::UnitY(), pitch_rad) * level;
}

}  // namespace mmvo
