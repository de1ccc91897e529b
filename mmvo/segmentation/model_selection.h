// Model selection, the last step of multi-model fitting: from clusters of points to motions.
// Each cluster's rigid motion is fitted with a robust, adaptive noise scale (the median
// normalised residual, so there is no fixed inlier threshold in metres); two motions are
// merged when one motion explains both parts about as well (a BIC test on the truncated
// residuals, in units of the parts' own noise); clusters too small to be a body become
// outliers; every point then goes to the motion that explains it best, within that motion's
// own scale, with a prior from the motions its nearest points belong to.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mmvo/segmentation/correspondence.h"

namespace mmvo {

struct ModelSelectionOptions {
  int min_points = 6;                // smallest body kept as a motion [points]
  double inlier_chi2 = 16.27;        // gate on the residual^2 in units of the model's scale
                                     // (99.9 % of chi-square with 3 DoF) in robust fits and
                                     // merge costs [chi-square]
  double assign_chi2 = 25.9;         // the reassignment's gate, in units of the motion's tail
                                     // scale (99.999 %): a motion of 1000 points loses 0.01 of
                                     // its inliers to it, not 1. Never tighter than inlier_chi2
                                     // at min_gate_scale [chi-square]
  int reassign_rounds = 2;           // reassign points and refit [rounds]
  double min_separation_sigmas = 2;  // motions that move the smaller one's points less than
                                     // this apart (median, stated sigmas) are merged [sigma]
  double max_relative_scale = 3;     // a motion whose noise scale exceeds the tightest motion's
                                     // by more than this factor is a fit to outliers
  double min_gate_scale = 1;         // inlier gates use at least this scale: the stated
                                     // sigmas bound how tight a gate can be [sigma units]
  int start_triplets = 16;           // exact fits of this many triplets of a cluster compete
                                     // with its least-squares fit as the start of the robust
                                     // fit (least median of squares) [count]
  double start_min_gain = 2;         // ... and replace it only when they divide its median
                                     // squared residual by at least this [ratio]
  int spatial_neighbours = 8;        // a point's prior for each motion is the share of its
                                     // this many nearest points (first key frame) that the
                                     // motion holds; 0: the motion's share of all points [count]
  double spatial_prior_weight = 1;   // ... mixed with the global share at this weight, as
                                     // pseudo-counts [points]
  int spatial_sweeps = 2;            // reassignments with the neighbours' labels, each from
                                     // the labels of the one before (synchronous); 0: the
                                     // global share alone [sweeps]
  double min_scale = 0.25;           // noise scales are at least this: the stated sigmas may be
                                     // too large (a real camera), but a handful of points can
                                     // fit too well by chance [sigma units]
  std::string Check() const;         // empty when valid
};

struct FittedMotion {
  Pose3 to_from_from = Pose3::Identity();
  double scale = 1;          // robust noise scale of its points (median) [sigma units]
  double tail_scale = 1;     // the same from the 90 % quantile, at least `scale`: sets the
                             // reassignment's gate and density [sigma units]
  std::vector<int> members;  // the points it explains
};

// Robust noise scale of `members` under `motion`: their median normalised residual over the
// median of a chi distribution with 3 DoF (1 when the stated sigmas are right), at least
// `min_scale`.
double NoiseScale(std::span<const Correspondence> c, std::span<const int> members,
                  const Pose3& motion, double min_scale);

// The start of a robust fit: `fit` (least squares over all members), or the one of
// `triplets` exact triplet fits with the least median squared residual over the members when
// that median is at least `min_gain` times smaller than the fit's. A few outliers in a small
// cluster can pull a least-squares fit so far that trimming at its own (inflated) scale keeps
// them. The triplets are fixed strides through `members`: no random source.
Pose3 LeastMedianStart(std::span<const Correspondence> c, std::span<const int> members,
                       const Pose3& fit, int triplets, double min_gain);

// Fits `members` with a robust refit (trimmed at the gate of its own scale). Empty when the
// points are degenerate or fewer than 3 survive.
std::optional<FittedMotion> FitRobustly(std::span<const Correspondence> c, std::vector<int> members,
                                        const ModelSelectionOptions& options);

// Clusters (point indices; they may overlap, as when motions of an earlier round are offered
// again beside new clusters) to a segmentation of all `c`. Motions are ordered by
// their number of points, most first; ties by their lowest point index. `neighbours` holds
// each point's nearest points in the first key frame, nearest first (NearestNeighbours), for
// the spatial prior of the reassignment; without them every point's prior is its motion's
// share of all points. Throws std::invalid_argument for invalid options or neighbour lists
// (a count other than the points', an index that is not another point).
Segmentation SelectModels(std::span<const Correspondence> c,
                          const std::vector<std::vector<int>>& clusters,
                          const ModelSelectionOptions& options,
                          std::span<const std::vector<int>> neighbours = {});

}  // namespace mmvo
