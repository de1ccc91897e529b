// Matching without a motion prediction: mutual best descriptor matches between the stereo
// features of two frames, with a distance cap, Lowe's ratio test and a flow gate. This is what
// associates features across key frames when no pose is known yet (the label tracker, the
// segmentation benchmark's key-frame pairs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mmvo/frontend/projection_matcher.h"
#include "mmvo/frontend/stereo_frame.h"
#include "mmvo/geometry/camera.h"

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
// gates. Ascending in `from`. With `from_usable` / `to_usable` (one flag per feature), only
// flagged features take part. Throws std::invalid_argument for invalid options or masks of
// another size than the frames.
std::vector<FeatureMatch> MatchFeatures(const StereoFrame& from, const StereoFrame& to,
                                        const DescriptorMatchOptions& options,
                                        const std::vector<uint8_t>* from_usable = nullptr,
                                        const std::vector<uint8_t>* to_usable = nullptr);

// The same with a prediction of how the static world moves between the frames (to = motion *
// from, in the left optical frames): each stereo feature of `from` is first looked for near
// where the motion puts it (MatchByProjection with `guided`, among the stereo features of
// `to`); the features left over on both sides are then matched as MatchFeatures does, so a
// mover that moves otherwise is still found within the flow gate. Near the prediction the
// search window holds one or two features where the flow gate holds tens, so a repetitive
// texture no longer fails the ratio test. Ascending in `from`.
std::vector<FeatureMatch> MatchFeaturesGuided(const StereoFrame& from, const StereoFrame& to,
                                              const StereoRig& rig, const Pose3& to_from_from,
                                              const ProjectionMatchOptions& guided,
                                              const DescriptorMatchOptions& options);

}  // namespace mmvo
