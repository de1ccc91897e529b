// Baseline: J-Linkage (Toldo and Fusiello, ECCV 2008). Each point's preference set is the set
// of hypotheses it is an inlier of (a fixed chi-square gate on its normalised residual);
// clusters merge, closest Jaccard distance first, each keeping the intersection of its
// members' sets, until no two clusters share a hypothesis. Clusters too small to be a body
// are outliers. The same hypothesis sampler as the permutation method, so the comparison is
// between the preference models, not the samples.
#pragma once

#include <cstdint>

#include "mmvo/segmentation/hypotheses.h"
#include "mmvo/segmentation/segmenter.h"

namespace mmvo {

// Defaults: the best of the settings tried on the benchmark
// (docs/notes/2026-12-segmentation-tuning.md).
struct JLinkageOptions {
  HypothesisSamplingOptions sampling{.neighbours = 40, .weighted_fit = true};
  int hypotheses = 1000;       // hypotheses sampled [count]
  double chi2_inlier = 16.27;  // 99.9 % of chi-square with 3 DoF (the permutation method's)
  int min_points = 6;          // smallest cluster kept as a motion [points]
  uint32_t seed = 1;           // hypothesis sampling
  std::string Check() const;   // empty when valid
};

class JLinkage : public MotionSegmenter {
 public:
  explicit JLinkage(const JLinkageOptions& options = {});
  std::string name() const override { return "j_linkage"; }
  Segmentation Segment(std::span<const Correspondence> correspondences) const override;

 private:
  JLinkageOptions options_;
};

}  // namespace mmvo
