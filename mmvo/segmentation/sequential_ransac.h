// Baseline: sequential RANSAC. Fit the rigid motion with the best MSAC score (chi-square gate
// on the residual normalised by each point's sigma), refine it on its inliers, remove them,
// repeat until the best motion has too few. Simple and fast, but greedy: a motion found early can
// swallow points of a similar one, and the threshold is fixed.
#pragma once

#include <cstdint>

#include "mmvo/segmentation/segmenter.h"

namespace mmvo {

struct SequentialRansacOptions {
  int iterations = 300;        // minimal samples per motion
  double chi2_inlier = 16.27;  // 99.9 % of chi-square with 3 DoF (the permutation method's)
  int min_inliers = 6;         // a motion needs at least this many points
  int max_motions = 10;        // stop after this many
  uint32_t seed = 1;           // sampling
  std::string Check() const;   // empty when valid
};

class SequentialRansac : public MotionSegmenter {
 public:
  explicit SequentialRansac(const SequentialRansacOptions& options = {});
  std::string name() const override { return "sequential_ransac"; }
  Segmentation Segment(std::span<const Correspondence> correspondences) const override;

 private:
  SequentialRansacOptions options_;
};

}  // namespace mmvo
