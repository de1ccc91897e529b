// Matching without a motion prediction: mutual best descriptor matches between the stereo
// features of two frames, with a distance cap, Lowe's ratio test and a flow gate. This is what
// associates features across key frames when no pose is known yet (the label tracker, the
// segmentation benchmark's key-frame pairs).
#pragma once

#include <string>
#include <vector>

#include "mmvo/frontend/stereo_frame.h"

namespace mmvo {

struct DescriptorMatchOptions {
  int max_hamming = 50;       // largest accepted descriptor distance [bits of 256]
  double ratio = 0.75;        // best distance must be below this times the second best
  double max_flow_px = 60;    // candidates at most this far from the feature's own pixel [px]
  std::string Check() const;  // empty when valid
};

struct FeatureMatch {
  int from = -1;  // feature index in the first frame
  int to = -1;    // feature index in the second frame
};

// Pairs (i, j) of stereo features (HasStereo() in both frames) where j is the best match of i
// in `to` and i the best match of j in `from`, each passing the distance, ratio and flow
// gates. Ascending in `from`. Throws std::invalid_argument for invalid options.
std::vector<FeatureMatch> MatchFeatures(const StereoFrame& from, const StereoFrame& to,
                                        const DescriptorMatchOptions& options);

}  // namespace mmvo
