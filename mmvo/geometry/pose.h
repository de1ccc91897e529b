// Rigid transforms and the naming rule of docs/frames.md: a pose `a_from_b` maps a point
// expressed in frame b into frame a (x_a = a_from_b * x_b).
#pragma once

#include <Eigen/Geometry>

namespace mmvo {

using Pose3 = Eigen::Isometry3d;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Builds a pose from a rotation and a translation.
Pose3 MakePose(const Mat3& rotation, const Vec3& translation);
Pose3 MakePose(const Quat& rotation, const Vec3& translation);

// Planar pose on the floor: position (x, y, z) and a yaw about world z [rad].
Pose3 PlanarPose(double x, double y, double z, double yaw_rad);

// Rotation about a unit axis by an angle [rad].
Mat3 AxisAngle(const Vec3& axis, double angle_rad);

// Interpolates between two poses: slerp on rotation, linear on translation; alpha in [0, 1].
Pose3 Interpolate(const Pose3& a, const Pose3& b, double alpha);

// Angle of the rotation of a pose [rad], in [0, pi]: atan2(sin, cos) with the sine from the
// skew-symmetric part (|axial vector of R - R^T| / 2) and the cosine from the trace
// ((trace R - 1) / 2), so it keeps full relative precision near 0 (where acos of the trace
// loses half the digits, and returns 0 below about 1e-8 rad) and near pi.
double RotationAngle(const Mat3& rotation);

// Base of a robot (x forward, y left, z up) to its optical camera frame (x right, y down,
// z forward), for a camera looking forward and pitched down by pitch_rad (positive = down).
Mat3 BaseFromOpticalRotation(double pitch_rad);

}  // namespace mmvo
