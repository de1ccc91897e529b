// Which persistent label each motion cluster of a key frame continues. A cluster carries the
// votes of its points (the labels their matches hold in the window, label_tracker.h); clusters
// and live labels are matched one to one by the Hungarian method on that vote mass, so the
// static world and every mover keep their labels. A matched pair holds when the label has at
// least min_share of the cluster's votes for labels no other cluster took (a mover that was
// static until it separated still carries static votes). A cluster left over continues the
// label its points vote for when its motion is that label's motion this key frame (the
// segmentation split one body); otherwise it is a new motion, when it is large enough.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mmvo {

struct ClusterAssociationOptions {
  double min_share = 0.5;         // a cluster continues a label that holds at least this share
                                  // of the votes its points cast (points matched nowhere in
                                  // the window cast none) [0..1]
  double min_votes = 5;           // fewer votes in all (summed coefficients): the cluster has
                                  // no history [feature-equivalents]
  int min_new_label_points = 15;  // a cluster that continues no label becomes a new one only
                                  // with this many points [count]
  std::string Check() const;      // empty when valid
};

struct ClusterEvidence {
  int points = 0;               // points of the cluster
  std::map<int, double> votes;  // label -> summed vote coefficients of its points
};

// What a cluster became.
struct ClusterLabel {
  static constexpr int kNew = -2;   // a new motion: give it a new label
  static constexpr int kNone = -1;  // too small to be a new motion: its points keep their votes
  int label = kNone;                // the label it continues, kNew or kNone
  bool merged = false;              // joined a label another cluster also continues
};

// `live`: the labels that may be continued. `same_motion(a, b)`: whether cluster a's points
// move with cluster b's motion (the segmentation split one body). Deterministic; ties go to
// the lower cluster and label.
std::vector<ClusterLabel> AssociateClusters(const std::vector<ClusterEvidence>& clusters,
                                            const std::vector<int>& live,
                                            const std::function<bool(int, int)>& same_motion,
                                            const ClusterAssociationOptions& options);

// The label of `candidates` that the most of `features` carried (`carried`: per feature of the
// key frame, the label its window vote continues), if at least `min_share` of them carried it;
// -1 if none. Ties go to the lower label. A group the motion scan finds again where a candidate
// was (the candidate's points, given back when the key frame did not confirm it) continues it.
int CarriedCandidate(const std::vector<int>& features, const std::vector<int>& carried,
                     const std::vector<int>& candidates, double min_share);

// The static world among clusters without history: the widest one (a background spans the
// corridor, a box, however near and however many of the points it holds, is a metre or two),
// ties to the larger cluster. `extents`: per cluster, the size of its points [m].
int StaticCluster(const std::vector<double>& extents, const std::vector<ClusterEvidence>& clusters);

}  // namespace mmvo
