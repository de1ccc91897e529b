// Temporal matching guided by a motion prediction: each known point is projected into the new
// frame with the predicted pose and matched to the feature with the nearest descriptor inside
// a window around the prediction (and, for stereo features, near the predicted right u).
#pragma once

#include <string>
#include <vector>

#include "mmvo/frontend/stereo_frame.h"

namespace mmvo {

struct ProjectionMatchOptions {
  double radius_px = 12;  // half side of the search window around the prediction [px]
  int max_hamming = 64;   // largest accepted descriptor distance [bits of 256]
  double ratio = 0.85;    // best distance must be below this times the second best
  std::string Check() const;
};

struct ProjectedPoint {
  Vec2 pixel;             // predicted left (u, v) [px]
  double u_right = -1;    // predicted right u [px]; negative: do not check it
  Descriptor descriptor;  // the point's appearance
};

// For each projected point, the index of its matched feature or -1. A feature claimed by
// several points goes to the one with the smallest descriptor distance. With `usable` (one
// flag per feature), only flagged features are candidates.
std::vector<int> MatchByProjection(const StereoFrame& frame,
                                   const std::vector<ProjectedPoint>& points,
                                   const ProjectionMatchOptions& options,
                                   const std::vector<uint8_t>* usable = nullptr);

}  // namespace mmvo
