// Stereo matching of left-image features along the same row of the rectified right image:
// sum of absolute differences over a square patch, a uniqueness test, a left-right consistency
// check, and a parabola through the cost minimum for sub-pixel disparity.
#pragma once

#include <string>
#include <vector>

#include "mmvo/frontend/features.h"
#include "mmvo/geometry/stereo.h"

namespace mmvo {

struct StereoMatchOptions {
  int patch_radius = 5;              // (2r + 1)^2 patch [px]
  int min_disparity_px = 1;          // nearest search bound... farthest points [px]
  int max_disparity_px = 96;         // nearest points: 0.44 m at fx b = 42 px m [px]
  double max_lr_difference_px = 1;   // left-right check tolerance [px]
  double uniqueness = 0.9;           // best cost must be below this times the second best
  double sigma_disparity_px = 0.25;  // assumed disparity noise for the depth uncertainty [px]
  std::string Check() const;         // empty when valid
};

struct StereoMatch {
  int feature = 0;       // index into the feature list
  double disparity = 0;  // u_left - u_right [px], sub-pixel
  StereoPoint point;     // triangulated in the left optical frame, with sigma_z
};

std::vector<StereoMatch> MatchStereo(const Image8& left, const Image8& right,
                                     const std::vector<Feature>& features, const StereoRig& rig,
                                     const StereoMatchOptions& options = {});

}  // namespace mmvo
