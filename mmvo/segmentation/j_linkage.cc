#include "mmvo/segmentation/j_linkage.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>

#include "mmvo/segmentation/permutation_segmenter.h"

namespace mmvo {
namespace {

// Preference sets as bit sets, one row of `words` 64-bit words per cluster.
class PreferenceSets {
 public:
  PreferenceSets(const ResidualMatrix& residuals, double chi2)
      : words_((int(residuals.cols()) + 63) / 64), bits_(size_t(residuals.rows()) * words_, 0) {
    for (int i = 0; i < int(residuals.rows()); ++i) {
      for (int h = 0; h < int(residuals.cols()); ++h) {
        if (residuals(i, h) <= chi2) Row(i)[h / 64] |= uint64_t(1) << (h % 64);
      }
    }
  }
  uint64_t* Row(int i) { return bits_.data() + size_t(i) * words_; }
  const uint64_t* Row(int i) const { return bits_.data() + size_t(i) * words_; }
  // Jaccard distance; 1 when disjoint or both empty.
  float Distance(int a, int b) const {
    int both = 0, either = 0;
    for (int w = 0; w < words_; ++w) {
      both += std::popcount(Row(a)[w] & Row(b)[w]);
      either += std::popcount(Row(a)[w] | Row(b)[w]);
    }
    return either == 0 ? 1.f : 1.f - float(both) / float(either);
  }
  void IntersectInto(int keep, int gone) {
    for (int w = 0; w < words_; ++w) Row(keep)[w] &= Row(gone)[w];
  }

 private:
  int words_;
  std::vector<uint64_t> bits_;
};

// Agglomerative clustering with each cluster's nearest neighbour cached; O(n^2) per pass of
// nearest-neighbour repairs, which J-Linkage's cost is known for.
std::vector<std::vector<int>> Agglomerate(PreferenceSets& sets, int n) {
  std::vector<std::vector<int>> members(n);
  std::vector<bool> alive(n, true);
  std::vector<int> nearest(n, -1);
  std::vector<float> nearest_distance(n, 1.f);
  auto repair = [&](int a) {
    nearest[a] = -1, nearest_distance[a] = 1.f;
    for (int b = 0; b < n; ++b) {
      if (b == a || !alive[b]) continue;
      const float d = sets.Distance(a, b);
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
    sets.IntersectInto(a, b);
    members[a].insert(members[a].end(), members[b].begin(), members[b].end());
    members[b].clear();
    alive[b] = false;
    // Only distances to the new a changed. Whoever pointed at a or b keeps a if it is still
    // as close (no other cluster can be closer), else needs a full search; others may now
    // prefer a.
    for (int i = 0; i < n; ++i) {
      if (!alive[i] || i == a) continue;
      const float d = sets.Distance(i, a);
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

}  // namespace

std::string JLinkageOptions::Check() const {
  if (std::string e = sampling.Check(); !e.empty()) return e;
  if (hypotheses < 1 || min_points < 3) return "hypotheses >= 1 and min_points >= 3 expected";
  if (!(chi2_inlier > 0)) return "chi2_inlier must be > 0";
  return "";
}

JLinkage::JLinkage(const JLinkageOptions& options) : options_(options) {
  if (std::string e = options.Check(); !e.empty()) {
    throw std::invalid_argument("J-Linkage options: " + e);
  }
}

Segmentation JLinkage::Segment(std::span<const Correspondence> input) const {
  return SegmentInCanonicalOrder(
      input, [this](std::span<const Correspondence> c) { return SegmentCanonical(c); });
}

Segmentation JLinkage::SegmentCanonical(std::span<const Correspondence> c) const {
  std::vector<int> everyone(c.size());
  for (int i = 0; i < int(c.size()); ++i) everyone[i] = i;
  std::mt19937 generator(options_.seed);
  const HypothesisSampler sampler(c, options_.sampling);
  std::vector<Pose3> hypotheses;
  for (int seed : SpreadSeeds(everyone, options_.hypotheses, generator)) {
    if (auto motion = sampler.Sample(seed, everyone, generator)) hypotheses.push_back(*motion);
  }
  Segmentation s;
  s.labels.assign(c.size(), Segmentation::kOutlier);
  if (!hypotheses.empty()) {
    PreferenceSets sets(NormalisedResiduals(c, hypotheses), options_.chi2_inlier);
    auto clusters = Agglomerate(sets, int(c.size()));
    std::stable_sort(clusters.begin(), clusters.end(),
                     [](const auto& a, const auto& b) { return a.size() > b.size(); });
    for (const std::vector<int>& cluster : clusters) {
      Pose3 motion;
      if (int(cluster.size()) < options_.min_points || !FitRigidMotion(c, cluster, &motion)) {
        continue;
      }
      for (int i : cluster) s.labels[i] = int(s.motions.size());
      s.motions.push_back(motion);
    }
  }
  return s;
}

}  // namespace mmvo
