#include "mmvo/segmentation/hypotheses.h"

#include <algorithm>
#include <cmath>

namespace mmvo {
namespace {

// Orthonormal frame of a triangle: x along a->b, z normal to its plane. Empty if degenerate.
std::optional<Eigen::Matrix3d> TriangleFrame(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 normal = ab.cross(ac);
  const double scale = std::max(ab.squaredNorm(), ac.squaredNorm());
  // sin(angle) below 1e-6: collinear up to rounding.
  if (!(normal.squaredNorm() > 1e-12 * scale * scale)) return std::nullopt;
  Eigen::Matrix3d frame;
  frame.col(0) = ab.normalized();
  frame.col(2) = normal.normalized();
  frame.col(1) = frame.col(2).cross(frame.col(0));
  return frame;
}

}  // namespace

std::string HypothesisSamplingOptions::Check() const {
  if (neighbours < 2) return "neighbours must be >= 2";
  if (!(distance_gate_sigmas > 0)) return "distance_gate_sigmas must be > 0";
  if (attempts_per_seed < 1) return "attempts_per_seed must be >= 1";
  return "";
}

std::optional<Pose3> TriadMotion(const Correspondence& a, const Correspondence& b,
                                 const Correspondence& c) {
  const auto from_frame = TriangleFrame(a.from, b.from, c.from);
  const auto to_frame = TriangleFrame(a.to, b.to, c.to);
  if (!from_frame || !to_frame) return std::nullopt;
  Pose3 motion = Pose3::Identity();
  motion.linear() = *to_frame * from_frame->transpose();
  // Centroids rather than vertex a: spreads the noise of the three points evenly.
  const Vec3 from_centre = (a.from + b.from + c.from) / 3, to_centre = (a.to + b.to + c.to) / 3;
  motion.translation() = to_centre - motion.linear() * from_centre;
  return motion;
}

HypothesisSampler::HypothesisSampler(std::span<const Correspondence> correspondences,
                                     const HypothesisSamplingOptions& options)
    : c_(correspondences), options_(options) {}

bool HypothesisSampler::KeepsDistances(int a, int b) const {
  const double from = (c_[a].from - c_[b].from).norm(), to = (c_[a].to - c_[b].to).norm();
  // The along-ray sigma: conservative, the pair's direction may lie along either ray.
  const double sigma2 = c_[a].SigmaRay() * c_[a].SigmaRay() + c_[b].SigmaRay() * c_[b].SigmaRay();
  const double gate = options_.distance_gate_sigmas;
  return (from - to) * (from - to) <= gate * gate * sigma2;
}

std::optional<Pose3> HypothesisSampler::Sample(int seed, std::span<const int> pool,
                                               std::mt19937& generator) const {
  // The seed's nearest neighbours in the pool (in the first key frame), by brute force: pools
  // hold at most a few thousand points and this runs once per hypothesis.
  std::vector<std::pair<double, int>> near;
  near.reserve(pool.size());
  for (int j : pool) {
    if (j != seed) near.emplace_back((c_[j].from - c_[seed].from).squaredNorm(), j);
  }
  const int count = std::min<int>(options_.neighbours, int(near.size()));
  if (count < 2) return std::nullopt;
  std::partial_sort(near.begin(), near.begin() + count, near.end());
  for (int attempt = 0; attempt < options_.attempts_per_seed; ++attempt) {
    const int first = int(generator() % count);
    const int second = int(generator() % (count - 1));
    const int b = near[first].second, c = near[second + (second >= first)].second;
    if (!KeepsDistances(seed, b) || !KeepsDistances(seed, c) || !KeepsDistances(b, c)) continue;
    if (!options_.weighted_fit) {
      if (auto motion = TriadMotion(c_[seed], c_[b], c_[c])) return motion;
      continue;
    }
    const int sample[3] = {seed, b, c};
    if (Pose3 motion; FitRigidMotion(c_, sample, &motion)) return motion;
  }
  return std::nullopt;
}

std::vector<int> SpreadSeeds(std::span<const int> pool, int count, std::mt19937& generator) {
  std::vector<int> order(pool.begin(), pool.end());
  // Fisher-Yates on raw words (std::shuffle's draws are implementation-defined).
  for (int i = int(order.size()) - 1; i > 0; --i) std::swap(order[i], order[generator() % (i + 1)]);
  std::vector<int> seeds;
  if (order.empty()) return seeds;
  seeds.reserve(count);
  for (int k = 0; k < count; ++k) seeds.push_back(order[k % order.size()]);
  return seeds;
}

ResidualMatrix NormalisedResiduals(std::span<const Correspondence> c,
                                   std::span<const Pose3> hypotheses) {
  const int n = int(c.size()), m = int(hypotheses.size());
  Eigen::Matrix3Xf from(3, n), to(3, n), ray(3, n);
  Eigen::RowVectorXf inverse_sigma2(n), extra_along(n);  // NormalisedResidual2's two weights
  for (int i = 0; i < n; ++i) {
    from.col(i) = c[i].from.cast<float>();
    to.col(i) = c[i].to.cast<float>();
    const double range = c[i].to.norm();
    ray.col(i) =
        range > 0 ? Eigen::Vector3f((c[i].to / range).cast<float>()) : Eigen::Vector3f::Zero();
    inverse_sigma2(i) = float(1.0 / (c[i].sigma * c[i].sigma));
    extra_along(i) = float(1.0 / (c[i].SigmaRay() * c[i].SigmaRay())) - inverse_sigma2(i);
  }
  // Points are centred on their mean first: float keeps its precision for scenes far from
  // the camera origin.
  const Eigen::Vector3f centre = from.rowwise().mean();
  from.colwise() -= centre;
  ResidualMatrix residuals(n, m);
  Eigen::Matrix3Xf moved(3, n);
  for (int h = 0; h < m; ++h) {
    const Eigen::Matrix3f rotation = hypotheses[h].linear().cast<float>();
    const Eigen::Vector3f shift =
        (hypotheses[h].translation() + hypotheses[h].linear() * centre.cast<double>())
            .cast<float>();
    moved.noalias() = rotation * from;
    moved.colwise() += shift;
    moved -= to;
    const Eigen::RowVectorXf along = moved.cwiseProduct(ray).colwise().sum();
    residuals.col(h) = (moved.colwise().squaredNorm().cwiseProduct(inverse_sigma2) +
                        along.cwiseProduct(along).cwiseProduct(extra_along))
                           .transpose();
  }
  return residuals;
}

}  // namespace mmvo
