// The floor seen from a camera: the plane every mover stands on and the static world holds.
#pragma once

#include <utility>

#include "mmvo/geometry/pose.h"

namespace mmvo {

// The floor in some frame (a camera's, an object's): a point p's height above it is
// up.dot(p) + offset.
struct GroundPlane {
  Vec3 up = Vec3::Zero();  // the world's up axis in that frame [unit]
  double offset = 0;       // the frame's origin's height above the floor [m]
  double Height(const Vec3& p) const { return up.dot(p) + offset; }
  // The same plane in frame a, given a_from_b with this plane in frame b.
  GroundPlane In(const Pose3& a_from_b) const {
    const Vec3 up_a = a_from_b.linear() * up;
    return {up_a, offset - up_a.dot(a_from_b.translation())};
  }
};

// The floor (world z = 0) in a camera placed at world_from_cam.
inline GroundPlane FloorInCamera(const Pose3& world_from_cam) {
  return {world_from_cam.linear().row(2).transpose(), world_from_cam.translation().z()};
}

// Two unit vectors spanning the floor, orthogonal to `up` (unit), in a fixed order: the floor's
// coordinates (e1 = up.unitOrthogonal(), e2 = up x e1).
inline std::pair<Vec3, Vec3> FloorBasis(const Vec3& up) {
  const Vec3 e1 = up.unitOrthogonal();
  return {e1, up.cross(e1)};
}

}  // namespace mmvo
