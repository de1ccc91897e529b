// Synthetic correspondence sets for tests and the segmentation benchmark (no rendering): a
// static background seen by a moving stereo camera plus independently moving objects, with
// stereo-like noise that grows with depth and a share of outliers. Seeded and deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mmvo/segmentation/correspondence.h"

namespace mmvo {

struct SyntheticMotionSpec {
  int points = 200;                   // points on this rigid body
  Vec3 centre{0, 0, 5};               // where its points are, in the first key frame [m]
  double extent_m = 1.0;              // half size of the cube the points fill [m]
  Vec3 translation{0, 0, 0};          // to_from_from translation [m]
  Vec3 rotation_axis_angle{0, 0, 0};  // to_from_from rotation vector [rad]
  std::string Check() const;          // empty when valid
};

struct SyntheticSegmentationOptions {
  std::vector<SyntheticMotionSpec> motions;  // the first is usually the background
  double outlier_share = 0.0;       // extra correspondences with a random `to`, per inlier [0..1]
  double sigma_at_1m = 0.002;       // along-ray (depth) sigma at 1 m, growing with depth^2 [m]
  double lateral_sigma_at_1m = -1;  // across-ray sigma at 1 m, growing with depth [m];
                                    // negative: the same as the along-ray sigma (isotropic)
  uint32_t seed = 1;                // of the point positions, the noise and the outliers
  std::string Check() const;        // empty when valid
};

struct SyntheticSegmentationCase {
  std::vector<Correspondence> correspondences;
  std::vector<int> labels;  // truth: index into options.motions, or Segmentation::kOutlier
  std::vector<Pose3> motions;
};

// Throws std::invalid_argument for options that Check() rejects.
SyntheticSegmentationCase MakeSyntheticCase(const SyntheticSegmentationOptions& options);

// The tests' standard scene: a background (400 points, 3-9 m) seen by a camera that moves
// 0.2 m and turns 2 degrees, plus two boxes (120 and 80 points) with clearly different motions.
SyntheticSegmentationOptions ThreeMotionScene(double sigma_at_1m, double lateral_sigma_at_1m,
                                              double outlier_share);

}  // namespace mmvo
