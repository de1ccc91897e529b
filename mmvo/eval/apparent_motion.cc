#include "mmvo/eval/apparent_motion.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mmvo {
namespace {

constexpr double kMinDepthM = 0.05;  // a corner nearer than this is behind the camera

// The pose of `trajectory` at `time_s`, if one lies within `tolerance_s` of it.
const Pose3* PoseAt(const Trajectory& trajectory, double time_s, double tolerance_s) {
  const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), time_s - tolerance_s,
                                   [](const StampedPose& p, double t) { return p.time_s < t; });
  if (it == trajectory.end() || std::abs(it->time_s - time_s) > tolerance_s) return nullptr;
  return &it->pose;
}

std::array<Vec3, 8> Corners(const Vec3& size_m) {
  std::array<Vec3, 8> corners;
  for (int k = 0; k < 8; ++k) {
    corners[k] = 0.5 * Vec3((k & 1 ? 1 : -1) * size_m.x(), (k & 2 ? 1 : -1) * size_m.y(),
                            (k & 4 ? 1 : -1) * size_m.z());
  }
  return corners;
}

}  // namespace

std::string ApparentMotionOptions::Check() const {
  if (!(window_s > 0)) return "window_s must be positive";
  if (!(min_px > 0)) return "min_px must be positive";
  return "";
}

std::vector<double> ApparentMotionPx(const Trajectory& world_from_cam,
                                     const Trajectory& world_from_object, const Vec3& size_m,
                                     const StereoRig& rig, double window_s) {
  std::vector<double> motion(world_from_cam.size(), 0.0);
  if (world_from_cam.size() < 2) return motion;
  const double half_frame_s = 0.5 * (world_from_cam[1].time_s - world_from_cam[0].time_s);
  const std::array<Vec3, 8> corners = Corners(size_m);
  for (size_t i = 0; i < world_from_cam.size(); ++i) {
    const double now_s = world_from_cam[i].time_s;
    const Pose3* now = PoseAt(world_from_object, now_s, half_frame_s);
    const Pose3* before = PoseAt(world_from_object, now_s - window_s, half_frame_s);
    if (!now || !before) continue;
    const Pose3 cam_from_world = world_from_cam[i].pose.inverse();
    double largest = 0;
    bool in_front = true;
    for (const Vec3& corner : corners) {
      const Vec3 moved = cam_from_world * (*now * corner);
      const Vec3 still = cam_from_world * (*before * corner);
      if (moved.z() < kMinDepthM || still.z() < kMinDepthM) {
        in_front = false;
        break;
      }
      const Vec2 d = rig.left.Project(moved) - rig.left.Project(still);
      const double disparity = rig.Disparity(moved.z()) - rig.Disparity(still.z());
      largest = std::max({largest, std::abs(d.x()), std::abs(d.y()), std::abs(disparity)});
    }
    if (in_front) motion[i] = largest;
  }
  return motion;
}

}  // namespace mmvo
