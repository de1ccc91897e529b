#include "mmvo/segmentation/sequential_ransac.h"

#include <algorithm>
#include <limits>
#include <random>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

// Inliers of a motion and its MSAC cost (residuals truncated at the gate; lower is better,
// and unlike a plain count it prefers the motion that fits its inliers tightly).
std::vector<int> Inliers(std::span<const Correspondence> c, const std::vector<int>& candidates,
                         const Pose3& motion, double chi2, double* cost) {
  std::vector<int> inliers;
  *cost = 0;
  for (int i : candidates) {
    const double r2 = NormalisedResidual2(c[i], motion);
    *cost += std::min(r2, chi2);
    if (r2 <= chi2) inliers.push_back(i);
  }
  return inliers;
}

}  // namespace

std::string SequentialRansacOptions::Check() const {
  if (iterations < 1 || min_inliers < 3 || max_motions < 1) {
    return "iterations >= 1, min_inliers >= 3 and max_motions >= 1 expected";
  }
  if (!(chi2_inlier > 0)) return "chi2_inlier must be > 0";
  return "";
}

SequentialRansac::SequentialRansac(const SequentialRansacOptions& options) : options_(options) {
  CheckOptions(options, "sequential RANSAC options");
}

Segmentation SequentialRansac::Segment(std::span<const Correspondence> c) const {
  CheckCorrespondences(c);
  Segmentation result;
  result.labels.assign(c.size(), Segmentation::kOutlier);
  std::vector<int> remaining(c.size());
  for (int i = 0; i < int(c.size()); ++i) remaining[i] = i;
  // Raw mt19937 words (fixed by the standard) keep the samples the same on every platform.
  std::mt19937 generator(options_.seed);
  const SequentialRansacOptions& o = options_;
  while (int(result.motions.size()) < o.max_motions && int(remaining.size()) >= o.min_inliers) {
    std::vector<int> best;
    double best_cost = std::numeric_limits<double>::infinity();
    Pose3 best_motion = Pose3::Identity();
    for (int it = 0; it < o.iterations; ++it) {
      int sample[3];
      for (int k = 0; k < 3; ++k) sample[k] = remaining[generator() % remaining.size()];
      if (sample[0] == sample[1] || sample[1] == sample[2] || sample[0] == sample[2]) continue;
      Pose3 motion;
      if (!FitRigidMotion(c, sample, &motion)) continue;
      double cost;
      std::vector<int> inliers = Inliers(c, remaining, motion, o.chi2_inlier, &cost);
      if (cost < best_cost) best = std::move(inliers), best_cost = cost, best_motion = motion;
    }
    if (int(best.size()) < o.min_inliers) break;
    // Local optimisation (as in LO-RANSAC): refit on the inliers while that lowers the cost.
    for (int refit_round = 0; refit_round < 3; ++refit_round) {
      Pose3 refit;
      if (!FitRigidMotion(c, best, &refit)) break;
      double cost;
      std::vector<int> refined = Inliers(c, remaining, refit, o.chi2_inlier, &cost);
      if (!(cost < best_cost)) break;
      best = std::move(refined), best_cost = cost, best_motion = refit;
    }
    const int label = int(result.motions.size());
    result.motions.push_back(best_motion);
    for (int i : best) result.labels[i] = label;
    std::erase_if(remaining, [&](int i) { return result.labels[i] == label; });
  }
  return result;
}

}  // namespace mmvo
