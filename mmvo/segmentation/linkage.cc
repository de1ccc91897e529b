#include "mmvo/segmentation/linkage.h"

#include <random>

namespace mmvo {

std::vector<Pose3> SampleHypothesesOverAll(std::span<const Correspondence> c,
                                           const HypothesisSamplingOptions& sampling, int count,
                                           uint32_t seed) {
  std::vector<int> everyone(c.size());
  for (int i = 0; i < int(c.size()); ++i) everyone[i] = i;
  std::mt19937 generator(seed);
  const HypothesisSampler sampler(c, sampling);
  std::vector<Pose3> hypotheses;
  for (int s : SpreadSeeds(everyone, count, generator)) {
    if (auto motion = sampler.Sample(s, everyone, generator)) hypotheses.push_back(*motion);
  }
  return hypotheses;
}

Segmentation ClustersToMotions(std::span<const Correspondence> c,
                               std::vector<std::vector<int>> clusters, int min_points) {
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  Segmentation s;
  s.labels.assign(c.size(), Segmentation::kOutlier);
  for (const std::vector<int>& cluster : clusters) {
    Pose3 motion;
    if (int(cluster.size()) < min_points || !FitRigidMotion(c, cluster, &motion)) continue;
    for (int i : cluster) s.labels[i] = int(s.motions.size());
    s.motions.push_back(motion);
  }
  return s;
}

}  // namespace mmvo
