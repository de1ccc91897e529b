// Pinhole camera and rectified stereo rig (docs/frames.md: optical frame x right, y down,
// z forward; the right camera sits at +baseline along x of the left one).
#pragma once

#include <string>

#include "mmvo/geometry/pose.h"

namespace mmvo {

// Inside mmvo (and the simulator) pixel (i, j) covers [i, i+1) x [j, j+1) and has its centre at
// (i + 0.5, j + 0.5): the continuous convention of a ray tracer. Files for outside tools
// (calib.txt, orbslam2.yaml) and OpenCV put that centre at integer (i, j). A pixel coordinate
// or principal point converts as continuous = opencv + kContinuousFromOpenCvPx.
constexpr double kContinuousFromOpenCvPx = 0.5;

struct PinholeCamera {
  int width = 672;    // image width [px]
  int height = 376;   // image height [px]
  double fx = 350.0;  // focal length along x [px]
  double fy = 350.0;  // focal length along y [px]
  double cx = 336.0;  // principal point x [px], continuous convention (pixel centres at +0.5)
  double cy = 188.0;  // principal point y [px], continuous convention

  // Pixel coordinates (u, v) of a point in the optical frame; pixel (i, j) covers
  // [i, i+1) x [j, j+1), so its centre is at (i + 0.5, j + 0.5).
  Vec2 Project(const Vec3& point_cam) const;
  // Point on the ray through (u, v) at z-depth z [m].
  Vec3 Unproject(const Vec2& pixel, double z) const;
  // Unit-less ray direction (z = 1) through (u, v).
  Vec3 Ray(const Vec2& pixel) const;
  bool Contains(const Vec2& pixel) const;
  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct StereoRig {
  PinholeCamera left;        // the right camera has the same intrinsics
  double baseline_m = 0.12;  // distance between the optical centres [m]

  // Left optical frame from right optical frame: the right camera is at +baseline along x.
  Pose3 LeftFromRight() const;
  // Disparity [px] of a point at z-depth z [m]: fx * baseline / z.
  double Disparity(double z) const;
};

}  // namespace mmvo
