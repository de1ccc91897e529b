// Rigid-motion hypotheses from minimal samples, shared by the multi-model fitting methods:
// three points drawn near each other (neighbours are likelier to share a motion), checked for
// the one thing a rigid motion must keep (pairwise distances), solved in closed form; and the
// matrix of every point's normalised residual to every hypothesis.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "mmvo/segmentation/correspondence.h"

namespace mmvo {

struct HypothesisSamplingOptions {
  int neighbours = 15;                // the other two points come from the seed's nearest [count]
  double distance_gate_sigmas = 4.0;  // pairwise distances must agree within this [sigma]
  int attempts_per_seed = 4;          // draws before a seed gives up
  bool weighted_fit = false;          // solve the triplet with FitRigidMotion (uses the
                                      // across/along-ray noise), else the exact triad
  std::string Check() const;          // empty when valid
};

// Exact rigid motion of three non-collinear correspondences (triad method: a frame built on
// the triangle in each key frame). Empty if the triangle is degenerate.
std::optional<Pose3> TriadMotion(const Correspondence& a, const Correspondence& b,
                                 const Correspondence& c);

// Each point's `k` nearest neighbours in the first key frame (a k-d tree), nearest first,
// itself left out.
std::vector<std::vector<int>> NearestNeighbours(std::span<const Correspondence> correspondences,
                                                int k);

// Draws hypotheses seeded at given points, the partners taken from `pool` (a subset of the
// correspondences, e.g. one cluster). Uses raw mt19937 words, so samples are the same on every
// platform.
class HypothesisSampler {
 public:
  HypothesisSampler(std::span<const Correspondence> correspondences,
                    const HypothesisSamplingOptions& options);
  // One hypothesis seeded at `seed` (which must be in `pool`), or empty when no valid sample
  // was found.
  std::optional<Pose3> Sample(int seed, std::span<const int> pool, std::mt19937& generator) const;
  // Each point's options.neighbours nearest points in the first key frame, nearest first.
  const std::vector<std::vector<int>>& neighbours() const { return neighbours_; }

 private:
  bool KeepsDistances(int a, int b) const;
  std::span<const Correspondence> c_;
  HypothesisSamplingOptions options_;
  std::vector<std::vector<int>> neighbours_;  // per point, nearest first
};

// Seeds for `count` hypotheses spread evenly over `pool`: a random order of the pool, cycled,
// so that every point seeds about count / |pool| hypotheses (small objects get their share).
std::vector<int> SpreadSeeds(std::span<const int> pool, int count, std::mt19937& generator);

// Row i holds point i's squared residual to each hypothesis, in units of its sigma.
using ResidualMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
ResidualMatrix NormalisedResiduals(std::span<const Correspondence> correspondences,
                                   std::span<const Pose3> hypotheses);

}  // namespace mmvo
