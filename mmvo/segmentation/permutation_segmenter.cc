#include "mmvo/segmentation/permutation_segmenter.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <tuple>

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string PermutationSegmenterOptions::Check() const {
  for (const std::string& e : {sampling.Check(), clustering.Check(), selection.Check()}) {
    if (!e.empty()) return e;
  }
  if (hypotheses < 1) return "hypotheses must be >= 1";
  if (!(guided_share >= 0 && guided_share <= 1)) return "guided_share in [0, 1] expected";
  if (!(explore_share > 0 && explore_share <= 1)) return "explore_share in (0, 1] expected";
  if (max_rounds < 1) return "max_rounds must be >= 1";
  if (!(lost.min_share > 0 && lost.min_share <= 1)) return "lost.min_share in (0, 1] expected";
  if (!(lost.max_growth >= 1)) return "lost.max_growth must be >= 1";
  if (selection.spatial_neighbours > sampling.neighbours) {
    return "selection.spatial_neighbours must be <= sampling.neighbours (the neighbours found)";
  }
  return "";
}

PermutationSegmenter::PermutationSegmenter(const PermutationSegmenterOptions& options)
    : options_(options) {
  CheckOptions(options, "permutation segmenter options");
}

namespace {

std::vector<int> CanonicalOrder(std::span<const Correspondence> c) {
  std::vector<int> order(c.size());
  for (int i = 0; i < int(c.size()); ++i) order[i] = i;
  auto key = [&](int i) {
    const Correspondence& p = c[i];
    return std::make_tuple(p.from.x(), p.from.y(), p.from.z(), p.to.x(), p.to.y(), p.to.z(),
                           p.sigma, p.sigma_ray);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  return order;
}

Segmentation InOriginalOrder(const Segmentation& s, std::span<const int> order) {
  Segmentation out;
  out.labels.assign(order.size(), Segmentation::kOutlier);
  for (size_t k = 0; k < order.size(); ++k) out.labels[order[k]] = s.labels[k];
  // Renumber by first appearance so that the labels do not depend on the canonical order.
  std::vector<int> renamed(s.motions.size(), -1);
  for (int& label : out.labels) {
    if (label < 0) continue;
    if (renamed[label] < 0) {
      renamed[label] = int(out.motions.size());
      out.motions.push_back(s.motions[label]);
    }
    label = renamed[label];
  }
  return out;
}

}  // namespace

Segmentation SegmentInCanonicalOrder(
    std::span<const Correspondence> c,
    const std::function<Segmentation(std::span<const Correspondence>)>& segment) {
  CheckCorrespondences(c);
  const std::vector<int> order = CanonicalOrder(c);
  std::vector<Correspondence> canonical;
  canonical.reserve(c.size());
  for (int i : order) canonical.push_back(c[i]);
  return InOriginalOrder(segment(canonical), order);
}

namespace {

// The share of points worst explained by the segmentation so far (outliers first, then by
// residual under their motion): where a motion not found yet would hide.
std::vector<int> PoorlyExplained(std::span<const Correspondence> c, const Segmentation& s,
                                 double share) {
  std::vector<std::pair<double, int>> by_residual;
  for (int i = 0; i < int(c.size()); ++i) {
    const double r2 = s.labels[i] < 0 ? std::numeric_limits<double>::infinity()
                                      : NormalisedResidual2(c[i], s.motions[s.labels[i]]);
    by_residual.push_back({-r2, i});  // worst first, ties by index
  }
  const size_t keep = std::max<size_t>(1, size_t(share * double(c.size())));
  std::partial_sort(by_residual.begin(), by_residual.begin() + std::min(keep, by_residual.size()),
                    by_residual.end());
  std::vector<int> seeds;
  for (size_t k = 0; k < std::min(keep, by_residual.size()); ++k) {
    seeds.push_back(by_residual[k].second);
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

// Each motion's points, in index order.
std::vector<std::vector<int>> MembersOfMotions(const Segmentation& s) {
  std::vector<std::vector<int>> members(s.motions.size());
  for (int i = 0; i < int(s.labels.size()); ++i) {
    if (s.labels[i] >= 0) members[s.labels[i]].push_back(i);
  }
  return members;
}

}  // namespace

void OfferLostMotions(const Segmentation& previous, const LostMotionOptions& o,
                      std::vector<std::vector<int>>* clusters) {
  std::vector<std::vector<int>> sorted = *clusters;  // the clusters' own order is kept
  for (auto& cluster : sorted) std::sort(cluster.begin(), cluster.end());
  // A cluster reproduces a motion when it holds most of its points and not many others.
  auto reproduces = [&](const std::vector<int>& cluster, const std::vector<int>& members) {
    std::vector<int> shared;
    std::set_intersection(cluster.begin(), cluster.end(), members.begin(), members.end(),
                          std::back_inserter(shared));
    return double(shared.size()) >= o.min_share * double(members.size()) &&
           double(cluster.size()) <= o.max_growth * double(members.size());
  };
  for (std::vector<int>& members : MembersOfMotions(previous)) {
    const bool reproduced = std::any_of(sorted.begin(), sorted.end(), [&](const auto& cluster) {
      return reproduces(cluster, members);
    });
    if (!reproduced) clusters->push_back(std::move(members));
  }
}

std::vector<Pose3> PermutationSegmenter::Hypotheses(std::span<const Correspondence> c,
                                                    const HypothesisSampler& sampler,
                                                    const Segmentation* previous,
                                                    std::mt19937& generator) const {
  std::vector<int> everyone(c.size());
  for (int i = 0; i < int(c.size()); ++i) everyone[i] = i;
  std::vector<Pose3> hypotheses;
  auto draw = [&](std::span<const int> seeds, std::span<const int> pool, int count) {
    for (int seed : SpreadSeeds(seeds, count, generator)) {
      if (auto motion = sampler.Sample(seed, pool, generator)) hypotheses.push_back(*motion);
    }
  };
  int global = options_.hypotheses;
  std::vector<int> global_seeds = everyone;
  if (previous && !previous->motions.empty()) {
    // Guided: the motions found are hypotheses themselves, and each gets an equal share of
    // new samples drawn among its own points, however few they are.
    const int found = int(previous->motions.size());
    hypotheses = previous->motions;
    const int per_motion = int(options_.guided_share * options_.hypotheses) / found;
    for (const std::vector<int>& members : MembersOfMotions(*previous)) {
      draw(members, members, per_motion);
    }
    global = options_.hypotheses - per_motion * found;
    global_seeds = PoorlyExplained(c, *previous, options_.explore_share);
  }
  draw(global_seeds, everyone, global);
  return hypotheses;
}

Segmentation PermutationSegmenter::SegmentCanonical(std::span<const Correspondence> c) const {
  Segmentation result;
  result.labels.assign(c.size(), Segmentation::kOutlier);
  std::mt19937 generator(options_.seed);
  const HypothesisSampler sampler(c, options_.sampling);
  for (int round = 0; round < options_.max_rounds; ++round) {
    const std::vector<Pose3> hypotheses =
        Hypotheses(c, sampler, round > 0 ? &result : nullptr, generator);
    if (hypotheses.empty()) break;
    const auto preferences =
        TopRankedHypotheses(NormalisedResiduals(c, hypotheses), options_.clustering.top_k);
    auto clusters = ClusterPreferences(preferences, int(hypotheses.size()), options_.clustering);
    // The motions found so far that this round's clustering did not reproduce compete again
    // as clusters of their own: a small body merged into a larger cluster is kept unless
    // model selection finds it indistinguishable.
    if (round > 0) OfferLostMotions(result, options_.lost, &clusters);
    Segmentation next = SelectModels(c, clusters, options_.selection, sampler.neighbours());
    const bool stable = round > 0 && SamePartition(next.labels, result.labels);
    result = std::move(next);
    if (stable) break;
  }
  return result;
}

Segmentation PermutationSegmenter::Segment(std::span<const Correspondence> c) const {
  return SegmentInCanonicalOrder(
      c, [this](std::span<const Correspondence> canonical) { return SegmentCanonical(canonical); });
}

}  // namespace mmvo
