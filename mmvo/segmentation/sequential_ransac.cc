#include "mmvo/segmentation/sequential_ransac.h"

#include <map>
#include <random>
#include <stdexcept>

namespace mmvo {
namespace {

std::vector<int> Inliers(std::span<const Correspondence> c, const std::vector<int>& candidates,
                         const Pose3& motion, double chi2) {
  std::vector<int> inliers;
  for (int i : candidates) {
    if (NormalisedResidual2(c[i], motion) <= chi2) inliers.push_back(i);
  }
  return inliers;
}

}  // namespace

bool SamePartition(std::span<const int> a, std::span<const int> b) {
  if (a.size() != b.size()) return false;
  std::map<int, int> a_to_b, b_to_a;
  for (size_t i = 0; i < a.size(); ++i) {
    if ((a[i] < 0) != (b[i] < 0)) return false;
    if (a[i] < 0) continue;
    const auto [ab, new_ab] = a_to_b.emplace(a[i], b[i]);
    const auto [ba, new_ba] = b_to_a.emplace(b[i], a[i]);
    if (ab->second != b[i] || ba->second != a[i]) return false;
  }
  return true;
}

std::string SequentialRansacOptions::Check() const {
  if (iterations < 1 || min_inliers < 3 || max_motions < 1) {
    return "iterations >= 1, min_inliers >= 3 and max_motions >= 1 expected";
  }
  if (!(chi2_inlier > 0)) return "chi2_inlier must be > 0";
  return "";
}

SequentialRansac::SequentialRansac(const SequentialRansacOptions& options) : options_(options) {
  if (std::string e = options.Check(); !e.empty()) {
    throw std::invalid_argument("sequential RANSAC options: " + e);
  }
}

Segmentation SequentialRansac::Segment(std::span<const Correspondence> c) const {
  Segmentation result;
  result.labels.assign(c.size(), Segmentation::kOutlier);
  std::vector<int> remaining(c.size());
  for (int i = 0; i < int(c.size()); ++i) remaining[i] = i;
  // Raw mt19937 words (fixed by the standard) keep the samples the same on every platform.
  std::mt19937 generator(options_.seed);
  const SequentialRansacOptions& o = options_;
  while (int(result.motions.size()) < o.max_motions && int(remaining.size()) >= o.min_inliers) {
    std::vector<int> best;
    Pose3 best_motion = Pose3::Identity();
    for (int it = 0; it < o.iterations; ++it) {
      int sample[3];
      for (int k = 0; k < 3; ++k) sample[k] = remaining[generator() % remaining.size()];
      if (sample[0] == sample[1] || sample[1] == sample[2] || sample[0] == sample[2]) continue;
      Pose3 motion;
      if (!FitRigidMotion(c, sample, &motion)) continue;
      std::vector<int> inliers = Inliers(c, remaining, motion, o.chi2_inlier);
      if (inliers.size() > best.size()) best = std::move(inliers), best_motion = motion;
    }
    if (int(best.size()) < o.min_inliers) break;
    // One refit on all inliers, which then decide the final set.
    if (Pose3 refit; FitRigidMotion(c, best, &refit)) {
      std::vector<int> refined = Inliers(c, remaining, refit, o.chi2_inlier);
      if (refined.size() >= best.size()) best = std::move(refined), best_motion = refit;
    }
    const int label = int(result.motions.size());
    result.motions.push_back(best_motion);
    for (int i : best) result.labels[i] = label;
    std::erase_if(remaining, [&](int i) { return result.labels[i] == label; });
  }
  return result;
}

}  // namespace mmvo
