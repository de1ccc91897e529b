// The label of every point of a key frame from two kinds of evidence: the cluster the
// segmentation put it in (its motion between the last two key frames) and the label its
// matches carry in the window (its history). A point that was static and now moves with a
// cluster of its own takes the cluster's label: that is how a mover is found. A point that
// carries a mover's label keeps it, even inside the static cluster, as long as it fits the
// motion of the mover's points: a far or slow mover is often too close to the ground's
// motion for the segmentation to split it off (its model selection wants a clear margin),
// while the points known to belong together still tell a distinct motion in sum. Whether
// they do is a likelihood-ratio (BIC) test per label, which also confirms young labels.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "mmvo/segmentation/correspondence.h"

namespace mmvo {

struct LabelEvidenceOptions {
  double inlier_chi2 = 16.27;        // a point fits a motion within this normalised residual^2
                                     // (chi-square, 3 dof, 99.9 %) [chi-square]
  double residual_cap_chi2 = 32.5;   // residuals are capped here in the test's costs, so one
                                     // wrong match weighs as one point [chi-square]
  double penalty_per_parameter = 1;  // the test wants the own motion to beat the cluster's by
                                     // this x 6 x ln(points) (BIC for 6 parameters)
  int min_points = 6;                // fewer points of a label: no motion of its own is fitted
  double keep_margin_chi2 = 4;       // a point keeps a distinct mover's label while it fits the
                                     // mover's motion at most this much worse than its
                                     // cluster's [chi-square]
  int keep_still_movers = 1;         // 1: the points of a mover in `still_keeps` keep its label
                                     // while the mover moves with their cluster (a box that
                                     // stops is still a body of its own); 0: the cluster
                                     // decides, as for a label spread onto the ground
  std::string Check() const;         // empty when valid
};

// One key frame's points (correspondences to the last key frame). A point voted for a mover but
// clustered with another label keeps the mover's label when the mover's points are distinct as
// a group and the point fits the mover's motion within inlier_chi2 and at most
// keep_margin_chi2 worse than its cluster's; otherwise its cluster decides. A point with a
// history (static or a mover) in the cluster of another known mover takes that mover's label
// only if the cluster's motion fits it keep_margin_chi2 better than its own label's motion (the
// static cluster's, or its mover's own): a cluster may mix bodies the segmentation could not
// split. An outlier of the segmentation keeps its history, and so does a point of a confirmed
// mover (`still_keeps`) that is not distinct now and whose label its motion backed before
// (`voted_verified`): it stands still, or moves as its cluster. A label its neighbours gave it
// (kNN) is not kept so: a mover's label spread onto the ground would outlast its error.
struct KeyframePoints {
  std::span<const Correspondence> correspondences;
  std::vector<int> cluster;           // per correspondence: its cluster, or -1 (outlier)
  std::vector<int> cluster_label;     // per cluster: the label it continues or starts, or -1
  std::vector<Pose3> cluster_motion;  // per cluster: its motion (to = motion * from)
  std::vector<int> voted;  // per correspondence: the label its window vote continues, or -1
  // Per correspondence: whether that label is backed by the point's motion (see
  // ResolvedLabels::verified); empty: all are.
  std::vector<uint8_t> voted_verified;
  // Mover labels known to move apart from the ground by other evidence (a longer baseline):
  // those marked true count as distinct whatever this key-frame pair shows.
  std::map<int, bool> distinct_elsewhere;
  // Mover labels whose points keep them while they move as their cluster does (confirmed
  // movers: a later key frame saw them move apart), when keep_still_movers is set.
  std::set<int> still_keeps;
};

struct ResolvedLabels {
  std::vector<int> labels;  // per correspondence: its label, or -1
  // Per correspondence: 1 when its motion backs the label (it is its cluster's, or fits its
  // mover's distinct motion), the history's flag when it only kept its history (an outlier of
  // the segmentation, a point of a mover standing still).
  std::vector<uint8_t> verified;
  // Per mover label with at least min_points voted points: their own motion, and whether it
  // explains them better than their clusters' motions by more than the penalty.
  std::map<int, Pose3> motions;
  std::map<int, bool> distinct;
};

// The static label is 0; other labels >= 1 are movers. Throws std::invalid_argument for inputs
// of inconsistent sizes or invalid options.
ResolvedLabels ResolveLabels(const KeyframePoints& points, const LabelEvidenceOptions& options);

}  // namespace mmvo
