// The permutation-preference core: each point ranks the hypotheses by its normalised residual
// and keeps the top k (its preference: an order, not a threshold); two points are alike when
// their top-k lists overlap, with overlaps near the top counting more; points are clustered by
// centroid linkage on those preferences.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "mmvo/segmentation/hypotheses.h"

namespace mmvo {

struct PreferenceClusteringOptions {
  int top_k = 20;                // hypotheses in a point's preference [count]
  int graph_neighbours = 10;     // each point is linked to its most alike points [count]
  int probe_ranks = 5;           // candidates for those share one of the first this many
                                 // hypotheses of both preferences [count]
  double core_similarity = 0.7;  // linked points this alike form a core before linkage [0..1]
  double link_similarity = 0.4;  // clusters merge while the cosine of their summed
                                 // preference vectors is at least this [0..1]
  std::string Check() const;     // empty when valid
};

// Row i: the indices of point i's top-k hypotheses, best first (ties by index). k is capped
// by the number of hypotheses.
std::vector<std::vector<int>> TopRankedHypotheses(const ResidualMatrix& residuals, int top_k);

// Rank-weighted overlap of two top-k lists, in [0, 1]: the cosine of their preference vectors
// where rank r (0 = best) carries weight (k - r) / k. 1 for identical lists.
double PreferenceSimilarity(std::span<const int> a, std::span<const int> b, int top_k);

// Clusters of point indices (each sorted), every point in exactly one.
std::vector<std::vector<int>> ClusterPreferences(const std::vector<std::vector<int>>& preferences,
                                                 int hypotheses,
                                                 const PreferenceClusteringOptions& options);

}  // namespace mmvo
