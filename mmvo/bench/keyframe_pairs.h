// Segmentation cases from a rendered dataset: pairs of frames a key-frame interval apart, the
// features of each triangulated by the real stereo front end and matched between the two by
// descriptor, as the pipeline would see them. Ground truth (instance ids, poses) is read only
// to label the correspondences for scoring: the instance under the feature in both frames, and
// a check that the body's true motion explains the correspondence within its stated noise
// (else the match or a stereo depth is wrong); anything else is a true outlier. A mover that stands
// still, or whose motion in the pair is below the noise, is labelled ground.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mmvo/bench/segmentation_benchmark.h"
#include "mmvo/frontend/descriptor_matcher.h"

namespace mmvo {

struct KeyframePairOptions {
  int interval = 5;              // frames between the two of a pair (the paper's rule) [frames]
  int pairs = 30;                // pairs spread evenly over the sequence [count]
  DescriptorMatchOptions match;  // mutual best descriptor matches between the two frames
  double pixel_sigma = 0.5;      // feature position noise for the correspondence sigma [px]
  double truth_chi2 = 16.27;     // a correspondence is right when its body's true motion
                                 // explains it within this normalised residual^2 (99.9 %)
  int min_body_points = 6;       // bodies with fewer correspondences are true outliers [count]
  double still_m = 0.005;        // a mover that moves less than this relative to the ground
  double still_deg = 0.3;        //   in the pair counts as static ground [m], [deg]
  double observable_sigmas = 2;  // a mover whose points the ground's motion explains within
                                 // this many stated sigmas (median) counts as ground: no
                                 // method can see its motion in this pair [sigma]
  std::string Check() const;     // empty when valid
};

// Throws InputError naming the file for a missing or malformed dataset part.
std::vector<SegmentationCase> KeyframePairCases(const std::filesystem::path& dataset,
                                                const KeyframePairOptions& options,
                                                const std::function<void(int, int)>& progress = {});

}  // namespace mmvo
