#include "mmvo/tracking/cluster_association.h"

#include <algorithm>
#include <stdexcept>

#include "mmvo/geometry/assignment.h"
#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

double TotalVotes(const ClusterEvidence& c) {
  double total = 0;
  for (const auto& [label, votes] : c.votes) total += votes;
  return total;
}

// The label's share of the votes the cluster's points cast; 0 without enough votes.
double Share(const ClusterEvidence& c, int label, const ClusterAssociationOptions& o) {
  const auto it = c.votes.find(label);
  const double total = TotalVotes(c);
  return it == c.votes.end() || total < o.min_votes ? 0.0 : it->second / total;
}

// The live label with the largest vote mass in the cluster (-1 when it votes for none).
int BestLabel(const ClusterEvidence& c, const std::vector<int>& live) {
  int best = -1;
  double mass = 0;
  for (int label : live) {
    const auto it = c.votes.find(label);
    if (it != c.votes.end() && it->second > mass) best = label, mass = it->second;
  }
  return best;
}

}  // namespace

std::string ClusterAssociationOptions::Check() const {
  if (!(min_share > 0 && min_share <= 1)) return "min_share must be in (0, 1]";
  if (min_new_label_points < 3) return "min_new_label_points must be >= 3";
  if (!(min_votes >= 0)) return "min_votes must be >= 0";
  return "";
}

std::vector<ClusterLabel> AssociateClusters(const std::vector<ClusterEvidence>& clusters,
                                            const std::vector<int>& live,
                                            const std::function<bool(int, int)>& same_motion,
                                            const ClusterAssociationOptions& options) {
  CheckOptions(options, "cluster association options");
  std::vector<ClusterLabel> result(clusters.size());
  std::map<int, int> cluster_of_label;  // the cluster that continues each label one to one
  if (!clusters.empty() && !live.empty()) {
    std::vector<std::vector<double>> mass(clusters.size(), std::vector<double>(live.size(), 0));
    for (size_t c = 0; c < clusters.size(); ++c) {
      for (size_t l = 0; l < live.size(); ++l) {
        const auto it = clusters[c].votes.find(live[l]);
        if (it != clusters[c].votes.end()) mass[c][l] = it->second;
      }
    }
    const std::vector<int> assignment = MaximumAssignment(mass);
    for (size_t c = 0; c < clusters.size(); ++c) {
      const int l = assignment[c];
      if (l < 0 || mass[c][l] < options.min_votes) continue;
      // The share among the labels no other cluster continues: a mover that was static until
      // it separated still carries static votes, which the background's cluster claims.
      double free = 0;
      for (size_t k = 0; k < live.size(); ++k) {
        const bool taken =
            std::find(assignment.begin(), assignment.end(), int(k)) != assignment.end() &&
            assignment[c] != int(k);
        if (!taken) free += mass[c][k];
      }
      if (mass[c][l] < options.min_share * free) continue;
      result[c].label = live[l];
      cluster_of_label[live[l]] = int(c);
    }
  }
  for (size_t c = 0; c < clusters.size(); ++c) {
    if (result[c].label >= 0) continue;
    // Left over: the label its points vote for, when its motion is that label's.
    const int best = BestLabel(clusters[c], live);
    if (best >= 0 && Share(clusters[c], best, options) >= options.min_share) {
      const auto owner = cluster_of_label.find(best);
      if (owner == cluster_of_label.end() || same_motion(int(c), owner->second)) {
        result[c] = {best, owner != cluster_of_label.end()};
        continue;
      }
    }
    if (clusters[c].points >= options.min_new_label_points) result[c].label = ClusterLabel::kNew;
  }
  return result;
}

int StaticCluster(const std::vector<double>& extents,
                  const std::vector<ClusterEvidence>& clusters) {
  if (extents.size() != clusters.size()) {
    throw std::invalid_argument("StaticCluster: extents and clusters differ in number");
  }
  int best = -1;
  for (size_t c = 0; c < clusters.size(); ++c) {
    if (best < 0 || extents[c] > extents[best] ||
        (extents[c] == extents[best] && clusters[c].points > clusters[best].points)) {
      best = int(c);
    }
  }
  return best;
}

int CarriedCandidate(const std::vector<int>& features, const std::vector<int>& carried,
                     const std::vector<int>& candidates, double min_share) {
  std::map<int, int> count;
  for (int f : features) {
    const int label = carried.at(size_t(f));
    if (std::find(candidates.begin(), candidates.end(), label) != candidates.end()) ++count[label];
  }
  int best = -1, most = 0;
  for (const auto& [label, n] : count) {
    if (n > most) best = label, most = n;
  }
  return best >= 0 && most >= min_share * double(features.size()) ? best : -1;
}

}  // namespace mmvo
