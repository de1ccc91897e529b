#include "mmvo/segmentation/preference_clustering.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

std::vector<float> RankWeights(int top_k) {
  std::vector<float> w(top_k);
  for (int r = 0; r < top_k; ++r) w[r] = float(top_k - r) / float(top_k);
  return w;
}

struct Edge {
  int a, b;  // a < b
  float similarity;
};

// Each point linked to its `neighbours` most alike points. Candidates are the points that
// have one of its first `probe` hypotheses among their own first `probe` (an inverted index
// over the top ranks), about `max_candidates` of them so that the cost stays linear; they are
// then scored exactly.
std::vector<Edge> SimilarityGraph(const std::vector<std::vector<int>>& preferences, int hypotheses,
                                  const PreferenceClusteringOptions& o) {
  const int n = int(preferences.size());
  const int k = preferences.empty() ? 0 : int(preferences[0].size());
  const std::vector<float> w = RankWeights(k);
  const int probe = std::min(o.probe_ranks, k);
  const int max_candidates = 4 * o.graph_neighbours;
  std::vector<std::vector<int>> users(hypotheses);  // by rank, then by point
  for (int r = 0; r < probe; ++r) {
    for (int i = 0; i < n; ++i) users[preferences[i][r]].push_back(i);
  }
  const float norm2 = [&] {
    float s = 0;
    for (float x : w) s += x * x;
    return s;
  }();
  std::vector<float> weight_of(hypotheses, 0.f);  // point i's weight per hypothesis
  std::vector<char> seen(n, 0);
  std::vector<std::pair<float, int>> scored;
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < k; ++r) weight_of[preferences[i][r]] = w[r];
    scored.clear();
    for (int r = 0; r < probe && int(scored.size()) < max_candidates; ++r) {
      // Each probe hypothesis offers an equal share of the candidates. A long list (a motion
      // found in an earlier round is in the top ranks of all its points) is sampled at an even
      // stride, with an offset that varies by point, so no part of the scene is favoured.
      const std::vector<int>& list = users[preferences[i][r]];
      const int share = (max_candidates + probe - 1) / probe;
      const int stride = std::max<int>(1, int(list.size()) / share);
      for (int t = (i * 7919) % stride; t < int(list.size()); t += stride) {
        const int j = list[t];
        if (j == i || seen[j]) continue;
        seen[j] = 1;
        float overlap = 0.f;
        for (int s = 0; s < k; ++s) overlap += weight_of[preferences[j][s]] * w[s];
        scored.push_back({-overlap / norm2, j});  // most alike first, ties by index
      }
    }
    const int keep = std::min<int>(o.graph_neighbours, int(scored.size()));
    std::partial_sort(scored.begin(), scored.begin() + keep, scored.end());
    for (int q = 0; q < keep; ++q) {
      const int j = scored[q].second;
      edges.push_back({std::min(i, j), std::max(i, j), -scored[q].first});
    }
    for (const auto& [minus_similarity, j] : scored) seen[j] = 0;
    for (int r = 0; r < k; ++r) weight_of[preferences[i][r]] = 0.f;
  }
  // A pair found from both ends appears twice; union-find and the linkage's adjacency lists
  // do not mind.
  return edges;
}

// Cores: points joined by the graph's edges of at least `core_similarity` (union-find). Cheap,
// and so strict that cores do not chain across motions; centroid linkage then works on cores.
std::vector<int> Cores(int n, const std::vector<Edge>& edges, double core_similarity) {
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const Edge& e : edges) {
    if (e.similarity < core_similarity) continue;
    const int ra = root(e.a), rb = root(e.b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::vector<int> core(n);
  for (int i = 0; i < n; ++i) core[i] = root(i);
  return core;
}

// Centroid linkage: every cluster carries the sum of its points' preference vectors; the
// most alike linked pair merges while its cosine is at least the threshold.
class CentroidLinkage {
 public:
  CentroidLinkage(const std::vector<std::vector<int>>& preferences, int hypotheses,
                  const std::vector<int>& core, const std::vector<Edge>& edges)
      : m_(hypotheses) {
    const int n = int(preferences.size());
    // Cluster ids: one per core, numbered by its root (the core's lowest point).
    std::vector<int> id(n, -1);
    int clusters = 0;
    for (int i = 0; i < n; ++i) {
      if (core[i] == i) id[i] = clusters++;
    }
    vectors_.assign(size_t(clusters) * m_, 0.f);
    norms_.resize(clusters), stamps_.assign(clusters, 0), members_.resize(clusters);
    alive_.assign(clusters, true), adjacency_.resize(clusters);
    for (int i = 0; i < n; ++i) {
      const int c = id[core[i]];
      const std::vector<float> w = RankWeights(preferences[i].size());
      for (int r = 0; r < int(w.size()); ++r) vectors_[size_t(c) * m_ + preferences[i][r]] += w[r];
      members_[c].push_back(i);
    }
    for (int c = 0; c < clusters; ++c) norms_[c] = Norm(c);
    for (const Edge& e : edges) {
      const int a = id[core[e.a]], b = id[core[e.b]];
      if (a != b) adjacency_[a].push_back(b), adjacency_[b].push_back(a);
    }
    for (int c = 0; c < clusters; ++c) {
      std::vector<int>& list = adjacency_[c];
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      for (int d : list) {
        if (d > c) Push(c, d);
      }
    }
  }

  std::vector<std::vector<int>> Run(double link_similarity) {
    while (!heap_.empty()) {
      const Link link = heap_.top();
      heap_.pop();
      if (!alive_[link.a] || !alive_[link.b] || stamps_[link.a] != link.stamp_a ||
          stamps_[link.b] != link.stamp_b) {
        continue;
      }
      if (link.similarity < link_similarity) break;
      Merge(link.a, link.b);
    }
    std::vector<std::vector<int>> clusters;
    for (int i = 0; i < int(alive_.size()); ++i) {
      if (!alive_[i]) continue;
      std::sort(members_[i].begin(), members_[i].end());
      clusters.push_back(std::move(members_[i]));
    }
    return clusters;
  }

 private:
  struct Link {
    float similarity;
    int a, b, stamp_a, stamp_b;
    bool operator<(const Link& o) const {  // max-heap on similarity, ties by lower indices
      if (similarity != o.similarity) return similarity < o.similarity;
      return a != o.a ? a > o.a : b > o.b;
    }
  };

  const float* Vector(int i) const { return vectors_.data() + size_t(i) * m_; }
  Eigen::Map<const Eigen::VectorXf> Map(int i) const { return {Vector(i), m_}; }
  float Norm(int i) const { return Map(i).norm(); }
  void Push(int a, int b) {
    const float dot = Map(a).dot(Map(b));
    const float denominator = norms_[a] * norms_[b];
    const float similarity = denominator > 0 ? dot / denominator : 0.f;
    heap_.push({similarity, std::min(a, b), std::max(a, b), stamps_[std::min(a, b)],
                stamps_[std::max(a, b)]});
  }
  void Merge(int a, int b) {
    // The larger cluster absorbs the smaller (fewer members moved).
    int keep = a, gone = b;
    if (members_[b].size() > members_[a].size()) std::swap(keep, gone);
    Eigen::Map<Eigen::VectorXf>(vectors_.data() + size_t(keep) * m_, m_) += Map(gone);
    norms_[keep] = Norm(keep);
    members_[keep].insert(members_[keep].end(), members_[gone].begin(), members_[gone].end());
    members_[gone].clear();
    alive_[gone] = false;
    ++stamps_[keep];
    std::vector<int> joined(adjacency_[keep]);
    joined.insert(joined.end(), adjacency_[gone].begin(), adjacency_[gone].end());
    std::sort(joined.begin(), joined.end());
    joined.erase(std::unique(joined.begin(), joined.end()), joined.end());
    std::erase_if(joined, [&](int nb) { return nb == keep || nb == gone || !alive_[nb]; });
    adjacency_[gone].clear();
    for (int nb : joined) {
      std::vector<int>& list = adjacency_[nb];
      std::erase(list, gone);
      if (std::find(list.begin(), list.end(), keep) == list.end()) list.push_back(keep);
      Push(keep, nb);
    }
    adjacency_[keep] = std::move(joined);
  }

  int m_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<float> vectors_, norms_;
  std::vector<int> stamps_;
  std::vector<std::vector<int>> members_;
  std::vector<bool> alive_;
  std::priority_queue<Link> heap_;
};

}  // namespace

std::string PreferenceClusteringOptions::Check() const {
  if (top_k < 1) return "top_k must be >= 1";
  if (graph_neighbours < 1) return "graph_neighbours must be >= 1";
  if (probe_ranks < 1) return "probe_ranks must be >= 1";
  if (!(link_similarity > 0 && link_similarity <= 1)) return "link_similarity in (0, 1] expected";
  if (!(core_similarity >= link_similarity && core_similarity <= 1)) {
    return "core_similarity in [link_similarity, 1] expected";
  }
  return "";
}

std::vector<std::vector<int>> TopRankedHypotheses(const ResidualMatrix& residuals, int top_k) {
  if (top_k < 1) throw std::invalid_argument("top_k must be >= 1");
  const int n = int(residuals.rows()), m = int(residuals.cols());
  const int k = std::min(top_k, m);
  std::vector<std::vector<int>> top(n);
  std::vector<float> value(k);
  std::vector<int> hypothesis(k);
  for (int i = 0; i < n; ++i) {
    // Insertion into a sorted list of the k best: after the first few, almost every residual
    // is rejected by one comparison. Strict comparisons keep ties in index order.
    const float* row = residuals.data() + size_t(i) * m;
    int count = 0;
    for (int h = 0; h < m; ++h) {
      const float v = row[h] == row[h] ? row[h] : std::numeric_limits<float>::infinity();
      if (count == k && !(v < value[k - 1])) continue;
      int at = count < k ? count++ : k - 1;
      while (at > 0 && v < value[at - 1]) {
        value[at] = value[at - 1], hypothesis[at] = hypothesis[at - 1];
        --at;
      }
      value[at] = v, hypothesis[at] = h;
    }
    top[i].assign(hypothesis.begin(), hypothesis.begin() + k);
  }
  return top;
}

double PreferenceSimilarity(std::span<const int> a, std::span<const int> b, int top_k) {
  if (top_k < 1 || int(a.size()) < top_k || int(b.size()) < top_k) {
    throw std::invalid_argument("preference similarity: two lists of at least top_k >= 1 expected");
  }
  const std::vector<float> w = RankWeights(top_k);
  double dot = 0, norm2 = 0;
  for (int r = 0; r < top_k; ++r) {
    norm2 += w[r] * w[r];
    for (int s = 0; s < top_k; ++s) {
      if (a[r] == b[s]) dot += w[r] * w[s];
    }
  }
  return dot / norm2;
}

std::vector<std::vector<int>> ClusterPreferences(const std::vector<std::vector<int>>& preferences,
                                                 int hypotheses,
                                                 const PreferenceClusteringOptions& options) {
  CheckOptions(options, "preference clustering options");
  const std::vector<Edge> edges = SimilarityGraph(preferences, hypotheses, options);
  const std::vector<int> core = Cores(int(preferences.size()), edges, options.core_similarity);
  return CentroidLinkage(preferences, hypotheses, core, edges).Run(options.link_similarity);
}

}  // namespace mmvo
