// The paper's motion segmentation: multi-model fitting in permutation (preference) space.
//  1. Sample rigid-motion hypotheses from triplets of nearby points.
//  2. Every point ranks them by its residual in units of its own sigma; its top k form its
//     preference (a permutation, so no inlier threshold is involved).
//  3. Points are clustered by rank-weighted overlap of their preferences.
//  4. Model selection: each cluster's motion with a robust, adaptive noise scale; alike
//     motions merged, tiny clusters made outliers, points reassigned to their best motion.
//  5. Guided rounds: new hypotheses drawn inside the motions found, then 2-4 again, until the
//     partition stops changing.
// Deterministic and independent of the input order: points are put in a canonical order
// first, and the random draws come from raw mt19937 words.
#pragma once

#include <cstdint>
#include <functional>

#include "mmvo/segmentation/hypotheses.h"
#include "mmvo/segmentation/model_selection.h"
#include "mmvo/segmentation/preference_clustering.h"
#include "mmvo/segmentation/segmenter.h"

namespace mmvo {

// When a guided round offers a motion of the round before again: when no new cluster
// reproduces it, i.e. holds at least `min_share` of its points and at most `max_growth` times
// as many points in all.
struct LostMotionOptions {
  double min_share = 0.8;    // [0..1] of the motion's points
  double max_growth = 1.25;  // cluster size over the motion's [ratio]
};

struct PermutationSegmenterOptions {
  HypothesisSamplingOptions sampling;
  PreferenceClusteringOptions clustering;
  ModelSelectionOptions selection;
  LostMotionOptions lost;       // motions of the round before offered again
  int hypotheses = 300;         // hypotheses per round [count]
  double guided_share = 0.7;    // share of a guided round's hypotheses drawn inside the
                                // motions found (the rest over all points) [0..1]
  double explore_share = 0.15;  // the rest of a guided round is seeded on this share of the
                                // points, those worst explained so far [0..1]
  int max_rounds = 3;           // first round plus guided rounds, at most [rounds]
  uint32_t seed = 1;            // hypothesis sampling
  std::string Check() const;    // empty when valid
};

class PermutationSegmenter : public MotionSegmenter {
 public:
  explicit PermutationSegmenter(const PermutationSegmenterOptions& options = {});
  std::string name() const override { return "permutation"; }
  Segmentation Segment(std::span<const Correspondence> correspondences) const override;

 private:
  Segmentation SegmentCanonical(std::span<const Correspondence> c) const;
  std::vector<Pose3> Hypotheses(std::span<const Correspondence> c, const HypothesisSampler& sampler,
                                const Segmentation* previous, std::mt19937& generator) const;
  PermutationSegmenterOptions options_;
};

// Runs `segment` on the points put in a canonical order (lexicographic on from, to, sigma,
// sigma_ray) and maps its result back, motions renumbered by their first point in the input
// order: the result then depends neither on the input order nor on its numbering. Checks the
// input first (CheckCorrespondences).
// Appends to `clusters` the points of each motion of `previous` that no cluster (of those
// given) reproduces, as a cluster of its own: a guided round's model selection then weighs
// again a body that this round's clustering merged into another.
void OfferLostMotions(const Segmentation& previous, const LostMotionOptions& options,
                      std::vector<std::vector<int>>* clusters);

Segmentation SegmentInCanonicalOrder(
    std::span<const Correspondence> c,
    const std::function<Segmentation(std::span<const Correspondence>)>& segment);

}  // namespace mmvo
