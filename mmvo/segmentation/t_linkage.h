// Baseline: T-Linkage (Magri and Fusiello, CVPR 2014), J-Linkage with soft preferences. A
// point's preference for a hypothesis is exp(-r / tau) for a normalised residual r up to
// 5 tau, else 0; clusters merge, least Tanimoto distance first, each keeping the element-wise
// minimum of its members' preferences, until no two clusters share a hypothesis. Clusters too
// small to be a body are outliers. The same sampler and hypotheses as J-Linkage, so the
// comparison is between the preference models.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "mmvo/segmentation/hypotheses.h"
#include "mmvo/segmentation/segmenter.h"

namespace mmvo {

// Defaults: the best of the settings tried on the benchmark
// (docs/notes/2026-12-segmentation-tuning.md).
struct TLinkageOptions {
  HypothesisSamplingOptions sampling{.neighbours = 40, .weighted_fit = true};  // J-Linkage's
  static constexpr int kMaxHypotheses = 100000;
  int hypotheses = 1000;      // hypotheses sampled; the votes take points x this floats [count]
  double tau = 1.2;           // preference decay: exp(-r / tau), votes end at 5 tau; the best
                              // of 0.5-2 on the benchmark [sigma units]
                              // (docs/notes/2026-12-segmentation-tuning.md)
  int min_points = 6;         // smallest cluster kept as a motion [points]
  uint32_t seed = 1;          // seed of the hypothesis sampling [-]
  std::string Check() const;  // empty when valid
};

// The points' soft preferences, one row per cluster (a cluster starts as one point), with
// their squared norms cached. Dense: a vectorised dot product over all hypotheses is faster
// than merging sparse lists.
class SoftPreferences {
 public:
  // `residuals2`: squared normalised residuals, point by hypothesis. A vote is exp(-r / tau)
  // for r <= 5 tau, else 0.
  SoftPreferences(const ResidualMatrix& residuals2, double tau);
  float Vote(int cluster, int hypothesis) const { return votes_(cluster, hypothesis); }
  // Tanimoto distance: 1 - <p, q> / (|p|^2 + |q|^2 - <p, q>); 1 when no vote is shared.
  float Distance(int a, int b) const;
  // The merged cluster's preference, in `keep`: the element-wise minimum.
  void IntersectInto(int keep, int gone);

 private:
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> votes_;
  Eigen::VectorXf norms2_;
};

class TLinkage : public MotionSegmenter {
 public:
  explicit TLinkage(const TLinkageOptions& options = {});
  std::string name() const override { return "t_linkage"; }
  Segmentation Segment(std::span<const Correspondence> correspondences) const override;

 private:
  TLinkageOptions options_;
};

}  // namespace mmvo
