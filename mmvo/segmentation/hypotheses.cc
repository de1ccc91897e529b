#include "mmvo/segmentation/hypotheses.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nanoflann.hpp>

#include "mmvo/io/check_options.h"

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

namespace {

// nanoflann's view of the points of the first key frame.
struct FromPoints {
  std::span<const Correspondence> c;
  size_t kdtree_get_point_count() const { return c.size(); }
  double kdtree_get_pt(size_t i, size_t axis) const { return c[i].from[int(axis)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using FromTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, FromPoints>,
                                        FromPoints, 3, uint32_t>;

}  // namespace

std::vector<std::vector<int>> NearestNeighbours(std::span<const Correspondence> c, int k) {
  std::vector<std::vector<int>> neighbours(c.size());
  if (c.empty() || k < 1) return neighbours;
  const FromPoints points{c};
  FromTree tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const size_t wanted = std::min(c.size(), size_t(k) + 1);
  std::vector<uint32_t> found(wanted);
  std::vector<double> distance2(wanted);
  for (size_t i = 0; i < c.size(); ++i) {
    const size_t n = tree.knnSearch(c[i].from.data(), wanted, found.data(), distance2.data());
    for (size_t q = 0; q < n && int(neighbours[i].size()) < k; ++q) {
      if (found[q] != i) neighbours[i].push_back(int(found[q]));
    }
  }
  return neighbours;
}

HypothesisSampler::HypothesisSampler(std::span<const Correspondence> correspondences,
                                     const HypothesisSamplingOptions& options)
    : c_(correspondences), options_(options) {
  CheckOptions(options, "hypothesis sampling options");
  // Every point's nearest neighbours, once: draws over all points use them.
  neighbours_ = NearestNeighbours(c_, options.neighbours);
}

bool HypothesisSampler::KeepsDistances(int a, int b) const {
  const double from = (c_[a].from - c_[b].from).norm(), to = (c_[a].to - c_[b].to).norm();
  // The along-ray sigma: conservative, the pair's direction may lie along either ray.
  const double sigma2 = c_[a].SigmaRay() * c_[a].SigmaRay() + c_[b].SigmaRay() * c_[b].SigmaRay();
  const double gate = options_.distance_gate_sigmas;
  return (from - to) * (from - to) <= gate * gate * sigma2;
}

std::optional<Pose3> HypothesisSampler::Sample(int seed, std::span<const int> pool,
                                               std::mt19937& generator) const {
  // The seed's nearest neighbours in the pool (in the first key frame): precomputed for the
  // whole set, by brute force inside a smaller pool (one cluster).
  std::vector<int> near;
  if (pool.size() == c_.size()) {
    near = neighbours_[seed];
  } else {
    std::vector<std::pair<double, int>> by_distance;
    by_distance.reserve(pool.size());
    for (int j : pool) {
      if (j != seed) by_distance.emplace_back((c_[j].from - c_[seed].from).squaredNorm(), j);
    }
    const int keep = std::min<int>(options_.neighbours, int(by_distance.size()));
    std::partial_sort(by_distance.begin(), by_distance.begin() + keep, by_distance.end());
    for (int q = 0; q < keep; ++q) near.push_back(by_distance[q].second);
  }
  const int count = int(near.size());
  if (count < 2) return std::nullopt;
  for (int attempt = 0; attempt < options_.attempts_per_seed; ++attempt) {
    const int first = int(generator() % count);
    const int second = int(generator() % (count - 1));
    const int b = near[first], c = near[second + (second >= first)];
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
  // Per point: position and ray in each key frame, 1 / sigma^2 and the along-ray share q
  // (see NormalisedResidual2).
  Eigen::Matrix3Xf from(3, n), to(3, n), to_ray(3, n), from_ray(3, n);
  Eigen::ArrayXf inverse_sigma2(n), q(n);
  for (int i = 0; i < n; ++i) {
    from.col(i) = c[i].from.cast<float>();
    to.col(i) = c[i].to.cast<float>();
    const double to_range = c[i].to.norm(), from_range = c[i].from.norm();
    to_ray.col(i) = to_range > 0 ? Eigen::Vector3f((c[i].to / to_range).cast<float>())
                                 : Eigen::Vector3f::UnitZ();
    from_ray.col(i) = from_range > 0 ? Eigen::Vector3f((c[i].from / from_range).cast<float>())
                                     : Eigen::Vector3f::UnitZ();
    inverse_sigma2(i) = float(1.0 / (c[i].sigma * c[i].sigma));
    q(i) = float(std::max(0.0, 0.5 * (c[i].SigmaRay() * c[i].SigmaRay() - c[i].sigma * c[i].sigma) /
                                   (c[i].sigma * c[i].sigma)));
  }
  // Points are centred on their mean first: float keeps its precision for scenes far from
  // the camera origin.
  const Eigen::Vector3f centre = from.rowwise().mean();
  from.colwise() -= centre;
  ResidualMatrix residuals(n, m);
  Eigen::Matrix3Xf error(3, n), turned_ray(3, n);
  for (int h = 0; h < m; ++h) {
    const Eigen::Matrix3f rotation = hypotheses[h].linear().cast<float>();
    const Eigen::Vector3f shift =
        (hypotheses[h].translation() + hypotheses[h].linear() * centre.cast<double>())
            .cast<float>();
    error.noalias() = rotation * from;
    error.colwise() += shift;
    error -= to;
    turned_ray.noalias() = rotation * from_ray;
    // The covariance sigma^2 (I + q (a a' + b b')) is diagonal in u1 ~ a + b and u2 ~ a - b
    // (and their normal), with variances sigma^2 (1 + q (1 +- a.b)) and sigma^2. With
    // e.(a +- b) = pa +- pb the residual is |e|^2 minus, per axis, the part its larger variance
    // forgives. Each part is at most |e|^2, so float loses only its own precision of |e|^2
    // (the Woodbury form lost (sigma_ray / sigma)^2 times more).
    const Eigen::ArrayXf pa = error.cwiseProduct(to_ray).colwise().sum().transpose().array();
    const Eigen::ArrayXf pb = error.cwiseProduct(turned_ray).colwise().sum().transpose().array();
    const Eigen::ArrayXf ab = to_ray.cwiseProduct(turned_ray).colwise().sum().transpose().array();
    const Eigen::ArrayXf forgiven = q * ((pa + pb).square() / (2 * (1 + q * (1 + ab))) +
                                         (pa - pb).square() / (2 * (1 + q * (1 - ab))));
    residuals.col(h) =
        ((error.colwise().squaredNorm().transpose().array() - forgiven).max(0.f) * inverse_sigma2)
            .matrix();
  }
  return residuals;
}

}  // namespace mmvo
