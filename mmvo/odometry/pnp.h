// Camera pose from 3D-2D correspondences: OpenCV's USAC framework (P3P minimal samples, local
// optimisation, MAGSAC++ scoring) with a fixed random state, so a run is repeatable.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mmvo/geometry/camera.h"

namespace mmvo {

struct PnpOptions {
  double threshold_px = 2.0;  // inlier reprojection threshold [px]
  double confidence = 0.999;  // RANSAC confidence
  int max_iterations = 300;   // RANSAC iteration cap
  uint32_t seed = 1;          // USAC random generator state
  std::string Check() const;
};

struct PnpResult {
  bool ok = false;
  Pose3 cam_from_ref = Pose3::Identity();
  std::vector<int> inliers;  // indices into the input
};

// points_ref: 3D in the reference frame; pixels: left (u, v) [px] (centres at +0.5, as the
// camera model; OpenCV only needs the same convention on both sides).
PnpResult SolvePnpUsac(const std::vector<Vec3>& points_ref, const std::vector<Vec2>& pixels,
                       const PinholeCamera& camera, const PnpOptions& options);

}  // namespace mmvo
