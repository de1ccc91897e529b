#include "mmvo/conversion/floor_motion.h"

#include <cmath>

namespace mmvo {

double TiltChange(const Pose3& moved, const Pose3& at_start, const Vec3& up) {
  const Vec3 carried = moved.linear() * at_start.linear().transpose() * up;
  return std::atan2(carried.cross(up).norm(), carried.dot(up));
}

Pose3 OnFloor(const Pose3& moved, const Pose3& at_start, const Vec3& up) {
  const Quat motion(Mat3(moved.linear() * at_start.linear().transpose()));
  // The twist about up: the part of the quaternion along up (angle 2 atan2(v.up, w)).
  const double twist = 2 * std::atan2(motion.vec().dot(up), motion.w());
  const Vec3 position =
      moved.translation() - up.dot(moved.translation() - at_start.translation()) * up;
  return MakePose(Mat3(AxisAngle(up, twist) * at_start.linear()), position);
}

}  // namespace mmvo
