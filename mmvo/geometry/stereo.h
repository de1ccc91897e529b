// Triangulation for a rectified stereo pair (docs/frames.md: the right camera at
// +baseline along x), with the depth uncertainty a disparity error produces.
#pragma once

#include "mmvo/geometry/camera.h"

namespace mmvo {

struct StereoPoint {
  Vec3 point_cam;    // in the left optical frame [m]
  double sigma_z_m;  // standard deviation of z for the given disparity sigma [m]
};

// (u, v): left pixel coordinates (pixel centres at +0.5); disparity d = u_left - u_right > 0
// [px]; sigma_d: its standard deviation [px]. z = fx b / d, sigma_z = z^2 / (fx b) sigma_d.
StereoPoint Triangulate(const StereoRig& rig, const Vec2& left_pixel, double disparity_px,
                        double sigma_disparity_px);

}  // namespace mmvo
