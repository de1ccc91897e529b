#include "mmvo/segmentation/model_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "mmvo/io/check_options.h"
#include "mmvo/segmentation/hypotheses.h"

namespace mmvo {
namespace {

// Median of the chi distribution with 3 degrees of freedom (sqrt of chi-square's 2.366).
constexpr double kChi3Median = 1.5382;

// 90 % quantile of the chi distribution with 3 degrees of freedom (sqrt of 6.251).
constexpr double kChi3Quantile90 = 2.5002;

// Reassignment gate on the normalised residual^2 of a motion: from its tail scale, so that a
// noise with heavier tails than a Gaussian (pixel quantisation, a still camera) keeps its
// tails, and never tighter than the inlier gate at the stated sigmas.
double Gate(const ModelSelectionOptions& o, const FittedMotion& m) {
  return std::max(o.assign_chi2 * m.tail_scale * m.tail_scale,
                  o.inlier_chi2 * o.min_gate_scale * o.min_gate_scale);
}

// Sets the median and tail noise scales of `m` from its members.
void MeasureScales(std::span<const Correspondence> c, const ModelSelectionOptions& o,
                   FittedMotion* m) {
  m->scale = NoiseScale(c, m->members, m->to_from_from, o.min_scale);
  m->tail_scale = m->scale;
  if (m->members.empty()) return;
  std::vector<double> r;
  for (int i : m->members) r.push_back(std::sqrt(NormalisedResidual2(c[i], m->to_from_from)));
  const size_t q = std::min(r.size() - 1, size_t(0.9 * double(r.size())));
  std::nth_element(r.begin(), r.begin() + q, r.end());
  m->tail_scale = std::max(m->scale, r[q] / kChi3Quantile90);
}

std::vector<int> Union(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> u(a);
  u.insert(u.end(), b.begin(), b.end());
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  return u;
}

// Truncated (MSAC) cost of points under a motion: residual^2 capped at the gate.
double TruncatedCost(std::span<const Correspondence> c, std::span<const int> members,
                     const Pose3& motion, double gate) {
  double cost = 0;
  for (int i : members) cost += std::min(NormalisedResidual2(c[i], motion), gate);
  return cost;
}

// How far apart two motions put the points of the smaller one: median over its points of the
// distance between the two predictions, in units of the stated sigmas.
double Separation(std::span<const Correspondence> c, const FittedMotion& a, const FittedMotion& b) {
  const FittedMotion& small = a.members.size() < b.members.size() ? a : b;
  const FittedMotion& large = &small == &a ? b : a;
  std::vector<double> r;
  for (int i : small.members) {
    Correspondence predicted = c[i];
    predicted.to = small.to_from_from * c[i].from;
    r.push_back(std::sqrt(NormalisedResidual2(predicted, large.to_from_from)));
  }
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r.empty() ? 0 : r[r.size() / 2];
}

// Truncated cost of the points of two parts, each under its own motion. A point may be in
// both (a motion carried over from an earlier round overlaps the new clusters): it counts
// once, at its better motion.
double SeparateCost(std::span<const Correspondence> c, const FittedMotion& a, const FittedMotion& b,
                    double gate) {
  std::vector<std::pair<int, double>> costs;  // (point, cost), from both parts
  for (const FittedMotion* part : {&a, &b}) {
    for (int i : part->members) {
      costs.emplace_back(i, std::min(NormalisedResidual2(c[i], part->to_from_from), gate));
    }
  }
  std::sort(costs.begin(), costs.end());  // a shared point's better cost first
  double sum = 0;
  for (size_t k = 0; k < costs.size(); ++k) {
    if (k == 0 || costs[k].first != costs[k - 1].first) sum += costs[k].second;
  }
  return sum;
}

// The merge test's joint fit stops after a step that moved the cost by less than this share
// of the BIC penalty: the last step changed MergeCost by less than 0.01. The joint fit of two
// bodies settles slowly, and the rest of it would mostly lower the joint cost, so an
// unfinished fit errs against merging.
constexpr double kJointFitTolerance = 0.01;

// Model selection between one motion for both parts and one each: how much the cost rises
// with one motion, in units of the parts' pooled noise variance, over the BIC penalty of the
// six parameters saved (6 ln n). At most 1: the single motion is as good; infinite when the
// union cannot be fit.
double MergeCost(std::span<const Correspondence> c, const ModelSelectionOptions& o,
                 const FittedMotion& a, const FittedMotion& b) {
  // Motions closer than the stated noise are one body whatever the fit says: nearby points
  // of one surface share stereo errors, which a test assuming independent noise reads as a
  // second motion.
  if (Separation(c, a, b) < o.min_separation_sigmas) return 0;
  const std::vector<int> both = Union(a.members, b.members);
  const double na = double(a.members.size()), nb = double(b.members.size());
  const double scale = (na * a.scale + nb * b.scale) / (na + nb);
  const double variance = scale * scale, gate = o.inlier_chi2 * variance;
  const double bic_penalty = 6.0 * std::log(double(both.size()));  // in units of the variance
  // From the larger part's motion: if one motion explains both, it is near that one.
  Pose3 joint = (a.members.size() >= b.members.size() ? a : b).to_from_from;
  if (!RefineRigidMotion(c, both, &joint, kJointFitTolerance * bic_penalty * variance)) {
    return std::numeric_limits<double>::infinity();
  }
  const double separate = SeparateCost(c, a, b, gate);
  const double rise = (TruncatedCost(c, both, joint, gate) - separate) / variance;
  return rise / bic_penalty;
}

// Merges the pair of motions that are most alike while the best pair is indistinguishable.
// The pairs' costs are kept: a merge changes only those of the merged motion.
void MergeAlike(std::span<const Correspondence> c, const ModelSelectionOptions& o,
                std::vector<FittedMotion>* motions) {
  const size_t n = motions->size();
  std::vector<std::vector<double>> cost(n, std::vector<double>(n));
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) cost[a][b] = MergeCost(c, o, (*motions)[a], (*motions)[b]);
  }
  std::vector<bool> alive(n, true);
  for (size_t remaining = n; remaining > 1; --remaining) {
    double best = std::numeric_limits<double>::infinity();
    size_t best_a = 0, best_b = 0;
    for (size_t a = 0; a < n; ++a) {
      for (size_t b = a + 1; b < n; ++b) {
        if (alive[a] && alive[b] && cost[a][b] < best) best = cost[a][b], best_a = a, best_b = b;
      }
    }
    if (!(best <= 1.0)) break;
    auto merged = FitRobustly(c, Union((*motions)[best_a].members, (*motions)[best_b].members), o);
    if (!merged) break;
    (*motions)[best_a] = std::move(*merged);
    alive[best_b] = false;
    for (size_t k = 0; k < n; ++k) {
      if (k == best_a || !alive[k]) continue;
      const double updated =
          MergeCost(c, o, (*motions)[std::min(k, best_a)], (*motions)[std::max(k, best_a)]);
      cost[std::min(k, best_a)][std::max(k, best_a)] = updated;
    }
  }
  std::vector<FittedMotion> kept;
  for (size_t k = 0; k < n; ++k) {
    if (alive[k]) kept.push_back(std::move((*motions)[k]));
  }
  *motions = std::move(kept);
}

// Drops motions whose noise scale is far above the best one's: every rigid body is seen by the
// same camera, so a motion that needs a much wider gate is a fit to outliers.
void DropWide(const ModelSelectionOptions& o, std::vector<FittedMotion>* motions) {
  double tightest = std::numeric_limits<double>::infinity();
  for (const FittedMotion& m : *motions) tightest = std::min(tightest, m.scale);
  std::erase_if(*motions,
                [&](const FittedMotion& m) { return m.scale > o.max_relative_scale * tightest; });
}

// Each point's normalised residual^2 under each motion (row-major, point by motion), or
// infinity where the motion's gate does not admit the point.
std::vector<double> GatedResiduals(std::span<const Correspondence> c,
                                   const ModelSelectionOptions& o,
                                   const std::vector<FittedMotion>& motions) {
  std::vector<double> r2(c.size() * motions.size());
  for (size_t k = 0; k < motions.size(); ++k) {
    const double gate = Gate(o, motions[k]);
    for (size_t i = 0; i < c.size(); ++i) {
      const double r = NormalisedResidual2(c[i], motions[k].to_from_from);
      r2[i * motions.size() + k] = r <= gate ? r : std::numeric_limits<double>::infinity();
    }
  }
  return r2;
}

// Each point's most probable motion among those whose gate admits it (kOutlier if none): a
// Gaussian mixture, the residual at the motion's tail scale plus its density's normaliser
// (3 ln scale^2) plus -2 log of the motion's prior at that point. The tail scale, not the
// median one: stereo residuals are heavy-tailed, and the points a choice hangs on lie in a
// motion's tail. At its median scale, a tight ground hands its tail points to any wider
// motion nearby, and a small box refitted on them moves towards the ground. `gated_r2` and
// `prior` are point by motion, row-major.
std::vector<int> MostProbable(std::span<const double> gated_r2, std::span<const double> prior,
                              const std::vector<FittedMotion>& motions, size_t points) {
  const size_t count = motions.size();
  std::vector<int> labels(points, Segmentation::kOutlier);
  for (size_t i = 0; i < points; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < count; ++k) {
      const double r2 = gated_r2[i * count + k];
      if (r2 == std::numeric_limits<double>::infinity()) continue;
      const double scale = motions[k].tail_scale;
      const double cost =
          r2 / (scale * scale) + 6 * std::log(scale) - 2 * std::log(prior[i * count + k]);
      if (cost < best) best = cost, labels[i] = int(k);
    }
  }
  return labels;
}

// Each point's prior for each motion (point by motion): the share of its first
// `spatial_neighbours` neighbours that `labels` gives the motion, mixed with the motion's
// global `share` at `spatial_prior_weight` pseudo-points. Neighbours that are outliers count
// for no motion.
std::vector<double> SpatialPriors(const ModelSelectionOptions& o, std::span<const int> labels,
                                  std::span<const std::vector<int>> neighbours,
                                  std::span<const double> share) {
  const size_t count = share.size();
  const double w = o.spatial_prior_weight;
  std::vector<double> prior(labels.size() * count);
  for (size_t i = 0; i < labels.size(); ++i) {
    const size_t counted = std::min(neighbours[i].size(), size_t(o.spatial_neighbours));
    std::span<double> row(prior.data() + i * count, count);
    for (size_t k = 0; k < count; ++k) row[k] = w * share[k];
    for (size_t q = 0; q < counted; ++q) {
      if (const int label = labels[neighbours[i][q]]; label >= 0) row[label] += 1;
    }
    for (double& p : row) p /= double(counted) + w;
  }
  return prior;
}

// Every point to its most probable motion, then motions refitted on their points and the
// small ones dropped. The prior first is each motion's share of the points, so an ambiguous
// far point goes to the larger body. With `neighbours`, sweeps follow in which the prior is
// the share of the point's nearest points that each motion held in the sweep before (mixed
// with the global share): a point that either motion explains, such as one near a spinning
// box's axis, goes with the surface it lies on.
void Reassign(std::span<const Correspondence> c, const ModelSelectionOptions& o,
              std::span<const std::vector<int>> neighbours, std::vector<FittedMotion>* motions) {
  std::vector<double> share;
  double assigned = 0;
  for (const FittedMotion& m : *motions) assigned += double(m.members.size());
  for (const FittedMotion& m : *motions) {
    share.push_back(std::max(1.0, double(m.members.size())) / std::max(1.0, assigned));
  }
  const std::vector<double> gated_r2 = GatedResiduals(c, o, *motions);
  std::vector<double> prior;
  for (size_t i = 0; i < c.size(); ++i) prior.insert(prior.end(), share.begin(), share.end());
  std::vector<int> labels = MostProbable(gated_r2, prior, *motions, c.size());
  const bool spatial = o.spatial_neighbours > 0 && !neighbours.empty();
  for (int sweep = 0; spatial && sweep < o.spatial_sweeps; ++sweep) {
    // Synchronous: every point reads the labels of the sweep before.
    prior = SpatialPriors(o, labels, neighbours, share);
    labels = MostProbable(gated_r2, prior, *motions, c.size());
  }
  for (FittedMotion& m : *motions) m.members.clear();
  for (int i = 0; i < int(c.size()); ++i) {
    if (labels[i] >= 0) (*motions)[labels[i]].members.push_back(i);
  }
  std::vector<FittedMotion> kept;
  for (FittedMotion& m : *motions) {
    if (int(m.members.size()) < o.min_points) continue;
    if (!RefineRigidMotion(c, m.members, &m.to_from_from)) continue;
    MeasureScales(c, o, &m);
    kept.push_back(std::move(m));
  }
  *motions = std::move(kept);
  DropWide(o, motions);
}

// Throws std::invalid_argument unless `neighbours` is empty or holds, for each of `points`
// points, indices of other points.
void CheckNeighbours(std::span<const std::vector<int>> neighbours, size_t points) {
  if (neighbours.empty()) return;
  if (neighbours.size() != points) {
    throw std::invalid_argument("model selection: " + std::to_string(neighbours.size()) +
                                " neighbour lists for " + std::to_string(points) + " points");
  }
  for (size_t i = 0; i < points; ++i) {
    for (int j : neighbours[i]) {
      if (j < 0 || size_t(j) >= points || size_t(j) == i) {
        throw std::invalid_argument("model selection: point " + std::to_string(i) +
                                    " has neighbour " + std::to_string(j) + ", not another point");
      }
    }
  }
}

}  // namespace

Pose3 LeastMedianStart(std::span<const Correspondence> c, std::span<const int> members,
                       const Pose3& fit, int triplets, double min_gain) {
  auto median_r2 = [&](const Pose3& motion) {
    std::vector<double> r2(members.size());
    for (size_t k = 0; k < members.size(); ++k) r2[k] = NormalisedResidual2(c[members[k]], motion);
    std::nth_element(r2.begin(), r2.begin() + r2.size() / 2, r2.end());
    return r2[r2.size() / 2];
  };
  Pose3 best = fit;
  const size_t n = members.size();
  if (n < 4 || triplets < 1) return best;
  const double fit_median = median_r2(fit);
  double best_median = fit_median;
  // Fixed triplets (thirds of the list, shifted): no random source, and each spans the
  // cluster's list order, which comes from the canonical point order.
  for (int t = 0; t < triplets; ++t) {
    const size_t i = (size_t(t) * 7919) % n;
    const size_t j = (i + n / 3 + size_t(t)) % n, k = (i + 2 * n / 3 + 2 * size_t(t)) % n;
    if (i == j || j == k || i == k) continue;
    const auto motion = TriadMotion(c[members[i]], c[members[j]], c[members[k]]);
    if (!motion) continue;
    const double median = median_r2(*motion);
    if (median < best_median) best_median = median, best = *motion;
  }
  // A cluster that is one body keeps its least-squares fit: a triplet fit that is only a
  // little better may fit a part of it, and trimming would then cut the rest.
  return best_median * min_gain <= fit_median ? best : fit;
}

std::string ModelSelectionOptions::Check() const {
  if (min_points < 3) return "min_points must be >= 3";
  if (start_triplets < 0) return "start_triplets must be >= 0";
  if (!(start_min_gain >= 1)) return "start_min_gain must be >= 1";
  if (!(inlier_chi2 > 0 && std::isfinite(inlier_chi2) && assign_chi2 > 0 &&
        std::isfinite(assign_chi2))) {
    return "inlier_chi2 and assign_chi2 must be finite and > 0";
  }
  if (reassign_rounds < 1) return "reassign_rounds must be >= 1";
  if (!(max_relative_scale >= 1)) return "max_relative_scale must be >= 1";
  if (!(min_separation_sigmas >= 0)) return "min_separation_sigmas must be >= 0";
  if (spatial_neighbours < 0) return "spatial_neighbours must be >= 0";
  if (spatial_sweeps < 0) return "spatial_sweeps must be >= 0";
  if (!(spatial_prior_weight > 0)) return "spatial_prior_weight must be > 0";
  if (!(min_scale > 0 && min_gate_scale > 0)) return "min_scale and min_gate_scale must be > 0";
  return "";
}

double NoiseScale(std::span<const Correspondence> c, std::span<const int> members,
                  const Pose3& motion, double min_scale) {
  if (members.empty()) return 1;
  std::vector<double> r(members.size());
  for (size_t k = 0; k < members.size(); ++k) {
    r[k] = std::sqrt(NormalisedResidual2(c[members[k]], motion));
  }
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return std::max(min_scale, r[r.size() / 2] / kChi3Median);
}

std::optional<FittedMotion> FitRobustly(std::span<const Correspondence> c, std::vector<int> members,
                                        const ModelSelectionOptions& o) {
  FittedMotion m;
  if (!FitRigidMotion(c, members, &m.to_from_from)) return std::nullopt;
  m.to_from_from = LeastMedianStart(c, members, m.to_from_from, o.start_triplets, o.start_min_gain);
  for (int round = 0; round < 2; ++round) {
    // The median scale here: a cluster may still hold points of other bodies, which would
    // widen its tail.
    const double gate_scale =
        std::max(NoiseScale(c, members, m.to_from_from, o.min_scale), o.min_gate_scale);
    std::vector<int> inliers;
    for (int i : members) {
      if (NormalisedResidual2(c[i], m.to_from_from) <= o.inlier_chi2 * gate_scale * gate_scale) {
        inliers.push_back(i);
      }
    }
    if (!RefineRigidMotion(c, inliers, &m.to_from_from)) return std::nullopt;
    members = std::move(inliers);
  }
  m.members = std::move(members);
  MeasureScales(c, o, &m);
  return m;
}

Segmentation SelectModels(std::span<const Correspondence> c,
                          const std::vector<std::vector<int>>& clusters,
                          const ModelSelectionOptions& o,
                          std::span<const std::vector<int>> neighbours) {
  CheckOptions(o, "model selection options");
  CheckNeighbours(neighbours, c.size());
  std::vector<FittedMotion> motions;
  for (const std::vector<int>& cluster : clusters) {
    if (int(cluster.size()) < o.min_points) continue;
    auto fitted = FitRobustly(c, cluster, o);
    if (fitted && int(fitted->members.size()) >= o.min_points) motions.push_back(*fitted);
  }
  DropWide(o, &motions);
  MergeAlike(c, o, &motions);
  // Points the motions held after the last reassignment that no merge followed.
  std::optional<std::vector<std::vector<int>>> unmerged;
  bool settled = false;
  for (int round = 0; round < o.reassign_rounds; ++round) {
    Reassign(c, o, neighbours, &motions);
    std::vector<std::vector<int>> members;
    for (const FittedMotion& m : motions) members.push_back(m.members);
    // The same owners as then: the refits give the same motions, so every further pass
    // (merges included) would change nothing.
    settled = unmerged && members == *unmerged;
    if (settled) break;
    const size_t before = motions.size();
    MergeAlike(c, o, &motions);
    if (motions.size() == before) {
      unmerged = std::move(members);
    } else {
      unmerged.reset();
    }
  }
  // A merge trims its union at the merged scale; the last pass gives every point its owner.
  if (!settled) Reassign(c, o, neighbours, &motions);
  std::sort(motions.begin(), motions.end(), [](const FittedMotion& a, const FittedMotion& b) {
    if (a.members.size() != b.members.size()) return a.members.size() > b.members.size();
    return a.members.front() < b.members.front();
  });
  Segmentation s;
  s.labels.assign(c.size(), Segmentation::kOutlier);
  for (const FittedMotion& m : motions) {
    for (int i : m.members) s.labels[i] = int(s.motions.size());
    s.motions.push_back(m.to_from_from);
  }
  return s;
}

}  // namespace mmvo
