#include "mmvo/tracking/label_evidence.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

constexpr int kStatic = 0;

void CheckSizes(const KeyframePoints& p) {
  const size_t n = p.correspondences.size();
  if (p.cluster.size() != n || p.voted.size() != n ||
      p.cluster_label.size() != p.cluster_motion.size() ||
      (!p.voted_verified.empty() && p.voted_verified.size() != n)) {
    throw std::invalid_argument("ResolveLabels: inputs of inconsistent sizes");
  }
  for (int c : p.cluster) {
    if (c >= int(p.cluster_label.size())) {
      throw std::invalid_argument("ResolveLabels: cluster index out of range");
    }
  }
}

// For each mover label voted by enough points, its own motion and the separation test.
void FitVotedMovers(const KeyframePoints& p, const LabelEvidenceOptions& o, ResolvedLabels* out) {
  std::map<int, std::vector<int>> voted_points;
  for (size_t i = 0; i < p.voted.size(); ++i) {
    if (p.voted[i] > kStatic) voted_points[p.voted[i]].push_back(int(i));
  }
  for (const auto& [label, members] : voted_points) {
    if (int(members.size()) < o.min_points) continue;
    Pose3 own;
    if (!FitRigidMotion(p.correspondences, members, &own)) continue;
    out->motions[label] = own;
    double own_cost = 0, cluster_cost = 0;
    int clustered = 0;
    for (int i : members) {
      if (p.cluster[i] < 0) continue;
      const Correspondence& c = p.correspondences[i];
      own_cost += std::min(NormalisedResidual2(c, own), o.residual_cap_chi2);
      cluster_cost +=
          std::min(NormalisedResidual2(c, p.cluster_motion[p.cluster[i]]), o.residual_cap_chi2);
      ++clustered;
    }
    const double penalty = o.penalty_per_parameter * 6 * std::log(std::max(clustered, 2));
    out->distinct[label] = clustered >= o.min_points && cluster_cost - own_cost > penalty;
  }
}

const Pose3* Find(const std::map<int, Pose3>& motions, int label) {
  const auto found = motions.find(label);
  return found == motions.end() ? nullptr : &found->second;
}

}  // namespace

std::string LabelEvidenceOptions::Check() const {
  if (!(inlier_chi2 > 0 && residual_cap_chi2 >= inlier_chi2)) {
    return "inlier_chi2 must be > 0 and residual_cap_chi2 >= inlier_chi2";
  }
  if (!(penalty_per_parameter >= 0)) return "penalty_per_parameter must be >= 0";
  if (min_points < 3) return "min_points must be >= 3";
  if (!(keep_margin_chi2 >= 0)) return "keep_margin_chi2 must be >= 0";
  if (keep_still_movers != 0 && keep_still_movers != 1) return "keep_still_movers must be 0 or 1";
  return "";
}

ResolvedLabels ResolveLabels(const KeyframePoints& p, const LabelEvidenceOptions& o) {
  CheckOptions(o, "label evidence options");
  CheckSizes(p);
  ResolvedLabels out;
  FitVotedMovers(p, o, &out);
  for (const auto& [label, apart] : p.distinct_elsewhere) {
    if (apart) out.distinct[label] = true;
  }
  out.labels.assign(p.correspondences.size(), -1);
  out.verified.assign(p.correspondences.size(), 1);
  const auto history_verified = [&](size_t i) -> uint8_t {
    return p.voted_verified.empty() || p.voted_verified[i];
  };
  // The labels with a history here (a cluster label no point voted for is new) and the static
  // cluster's motion.
  const std::set<int> voted_labels(p.voted.begin(), p.voted.end());
  const Pose3* static_motion = nullptr;
  for (size_t c = 0; c < p.cluster_label.size(); ++c) {
    if (p.cluster_label[c] == kStatic && !static_motion) static_motion = &p.cluster_motion[c];
  }
  for (size_t i = 0; i < p.correspondences.size(); ++i) {
    const int cluster_label = p.cluster[i] >= 0 ? p.cluster_label[p.cluster[i]] : -1;
    const int voted = p.voted[i];
    int& label = out.labels[i];
    if (voted >= kStatic && cluster_label > kStatic && cluster_label != voted &&
        voted_labels.count(cluster_label)) {
      // A known mover's cluster takes a point with another history only on clear evidence: the
      // cluster's motion may be a compromise of bodies the segmentation could not split.
      const Pose3* own = voted == kStatic ? static_motion : Find(out.motions, voted);
      if (own) {
        const Correspondence& c = p.correspondences[i];
        const double other = NormalisedResidual2(c, p.cluster_motion[p.cluster[i]]);
        label = other + o.keep_margin_chi2 < NormalisedResidual2(c, *own) ? cluster_label : voted;
        continue;
      }
    }
    if (voted <= kStatic || cluster_label == voted) {
      // No history, or a static one: the motion this key frame shows decides.
      label = cluster_label >= 0 ? cluster_label : voted;
      if (cluster_label < 0) out.verified[i] = history_verified(i);
      continue;
    }
    if (cluster_label < 0) {  // an outlier of the segmentation keeps its history
      label = voted;
      out.verified[i] = history_verified(i);
      continue;
    }
    // A mover's point inside another label's cluster keeps the mover's label only while the
    // mover's points, as a group, move apart from their clusters and the point fits the
    // mover's motion about as well as its cluster's: otherwise the label was spread onto the
    // ground (wrong matches, neighbours) or the mover stands still, and the cluster decides.
    const auto motion = out.motions.find(voted);
    const auto distinct = out.distinct.find(voted);
    if (motion == out.motions.end() || !distinct->second) {
      // Not distinct: a label spread onto the ground goes back to the cluster; a confirmed mover
      // that moves as the cluster does (it stopped) keeps its points.
      const bool still = o.keep_still_movers && p.still_keeps.count(voted) &&
                         motion != out.motions.end() && history_verified(i);
      label = still ? voted : cluster_label;
      continue;
    }
    const Correspondence& c = p.correspondences[i];
    const double own = NormalisedResidual2(c, motion->second);
    const double other = NormalisedResidual2(c, p.cluster_motion[p.cluster[i]]);
    label = own <= o.inlier_chi2 && own <= other + o.keep_margin_chi2 ? voted : cluster_label;
  }
  return out;
}

}  // namespace mmvo
