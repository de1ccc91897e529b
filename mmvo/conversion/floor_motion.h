// Bodies that move on the floor: they turn about the floor's up and slide along the floor, so
// each keeps its tilt and the height of each of its points. The per-object odometry estimates
// six degrees of freedom; the yaw of a face seen from behind is weak (only depth differences
// across it carry it), and so are its pitch and roll, which this motion model removes.
#pragma once

#include "mmvo/geometry/pose.h"

namespace mmvo {

// The angle between the floor's up carried by the body's motion from `at_start` to `moved`
// (both world_from_object of one body frame) and up itself: zero for a motion on the floor [rad].
double TiltChange(const Pose3& moved, const Pose3& at_start, const Vec3& up);

// `moved` brought onto a motion on the floor from `at_start`: its rotation is at_start's turned
// about `up` (unit, world frame) by the twist of the motion it made (swing-twist decomposition),
// and its origin keeps at_start's height along up (its position along the floor is kept).
Pose3 OnFloor(const Pose3& moved, const Pose3& at_start, const Vec3& up);

}  // namespace mmvo
