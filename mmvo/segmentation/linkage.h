// What J-Linkage and T-Linkage share: hypotheses sampled over all points, agglomerative
// clustering of the points' preferences (closest pair first, a merged cluster keeping the
// intersection of its members' preferences, until no two clusters share a hypothesis), and
// the clusters fitted as motions. Only the preference model differs: a set of hypotheses
// (J-Linkage) or a vector of soft votes (T-Linkage).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mmvo/segmentation/correspondence.h"
#include "mmvo/segmentation/hypotheses.h"

namespace mmvo {

// `count` hypotheses, one per seed spread over all points, in the order drawn.
std::vector<Pose3> SampleHypothesesOverAll(std::span<const Correspondence> c,
                                           const HypothesisSamplingOptions& sampling, int count,
                                           uint32_t seed);

// Clusters (largest first, ties in their order) to a segmentation: each cluster of at least
// `min_points` that can be fitted is a motion, every other point an outlier.
Segmentation ClustersToMotions(std::span<const Correspondence> c,
                               std::vector<std::vector<int>> clusters, int min_points);

// Agglomerative clustering of `n` points. `Preferences` gives `float Distance(a, b) const` in
// [0, 1] (1: no hypothesis in common) and `void IntersectInto(keep, gone)`. Each cluster's
// nearest neighbour is cached; a merge repairs only those that pointed at the merged pair.
// O(n^2) distances per pass of repairs, which these methods' cost is known for. Clusters in
// the order of their lowest point, each sorted.
template <class Preferences>
std::vector<std::vector<int>> Agglomerate(Preferences& preferences, int n) {
  std::vector<std::vector<int>> members(n);
  std::vector<bool> alive(n, true);
  std::vector<int> nearest(n, -1);
  std::vector<float> nearest_distance(n, 1.f);
  auto repair = [&](int a) {
    nearest[a] = -1, nearest_distance[a] = 1.f;
    for (int b = 0; b < n; ++b) {
      if (b == a || !alive[b]) continue;
      const float d = preferences.Distance(a, b);
      if (d < nearest_distance[a]) nearest_distance[a] = d, nearest[a] = b;
    }
  };
  for (int i = 0; i < n; ++i) members[i] = {i};
  for (int i = 0; i < n; ++i) repair(i);
  while (true) {
    int a = -1;
    for (int i = 0; i < n; ++i) {
      if (alive[i] && nearest[i] >= 0 && (a < 0 || nearest_distance[i] < nearest_distance[a]))
        a = i;
    }
    if (a < 0 || !(nearest_distance[a] < 1.f)) break;
    const int b = nearest[a];
    preferences.IntersectInto(a, b);
    members[a].insert(members[a].end(), members[b].begin(), members[b].end());
    members[b].clear();
    alive[b] = false;
    // Only distances to the new a changed. Whoever pointed at a or b keeps a if it is still
    // as close (no other cluster can be closer), else needs a full search; others may now
    // prefer a.
    for (int i = 0; i < n; ++i) {
      if (!alive[i] || i == a) continue;
      const float d = preferences.Distance(i, a);
      if (nearest[i] == a || nearest[i] == b) {
        if (d <= nearest_distance[i]) {
          nearest_distance[i] = d, nearest[i] = a;
        } else {
          repair(i);
        }
      } else if (d < nearest_distance[i]) {
        nearest_distance[i] = d, nearest[i] = a;
      }
    }
    repair(a);
  }
  std::vector<std::vector<int>> clusters;
  for (int i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    std::sort(members[i].begin(), members[i].end());
    clusters.push_back(std::move(members[i]));
  }
  return clusters;
}

// A linkage method end to end on points in canonical order: hypotheses from `options`
// (sampling, hypotheses, seed), the preferences `make_preferences` builds from their squared
// normalised residuals, clustering, and the clusters of at least `options.min_points` as
// motions.
template <class Options, class MakePreferences>
Segmentation SegmentByLinkage(std::span<const Correspondence> c, const Options& options,
                              MakePreferences make_preferences) {
  const std::vector<Pose3> hypotheses =
      SampleHypothesesOverAll(c, options.sampling, options.hypotheses, options.seed);
  if (hypotheses.empty()) return ClustersToMotions(c, {}, options.min_points);
  auto preferences = make_preferences(NormalisedResiduals(c, hypotheses));
  return ClustersToMotions(c, Agglomerate(preferences, int(c.size())), options.min_points);
}

}  // namespace mmvo
