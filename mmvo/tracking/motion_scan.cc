#include "mmvo/tracking/motion_scan.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <numeric>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

struct Cloud {
  std::vector<Vec3> points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t axis) const { return points[i][int(axis)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 3, uint32_t>;

// The cloud's points within `radius` of `at` (indices into the cloud).
std::vector<int> Within(const Tree& tree, const Vec3& at, double radius) {
  std::vector<std::pair<uint32_t, double>> found;
  tree.radiusSearch(at.data(), radius * radius, found, nanoflann::SearchParams(32, 0, false));
  std::vector<int> indices;
  indices.reserve(found.size());
  for (const auto& f : found) indices.push_back(int(f.first));
  return indices;
}

double Extent(std::span<const Correspondence> c, std::span<const int> members) {
  Vec3 low = Vec3::Constant(1e300), high = Vec3::Constant(-1e300);
  for (int i : members) low = low.cwiseMin(c[i].to), high = high.cwiseMax(c[i].to);
  return members.empty() ? 0 : (high - low).norm();
}

// Union-find root with path halving.
int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

double CappedCost(std::span<const Correspondence> c, std::span<const int> members,
                  const Pose3& motion, double cap) {
  double cost = 0;
  for (int i : members) cost += std::min(NormalisedResidual2(c[i], motion), cap);
  return cost;
}

}  // namespace

std::string MotionScanOptions::Check() const {
  if (!(neighbour_radius_m > 0 && neighbour_radius_per_m >= 0)) {
    return "neighbour_radius_m must be > 0 and neighbour_radius_per_m >= 0";
  }
  if (min_neighbours < 1) return "min_neighbours must be >= 1";
  if (!(shift_chi2 > 0 && inlier_chi2 > 0 && residual_cap_chi2 > 0)) {
    return "shift_chi2, inlier_chi2 and residual_cap_chi2 must be > 0";
  }
  if (min_points < 3) return "min_points must be >= 3";
  if (!(max_extent_m > 0)) return "max_extent_m must be > 0";
  if (!(penalty_per_parameter >= 0 && min_gain_chi2 >= 0)) {
    return "penalty_per_parameter and min_gain_chi2 must be >= 0";
  }
  if (grow_rounds < 0 || !(grow_margin_chi2 >= 0)) {
    return "grow_rounds and grow_margin_chi2 must be >= 0";
  }
  if (!(shed_margin_chi2 >= 0)) return "shed_margin_chi2 must be >= 0 (0: none shed)";
  return "";
}

bool MovesApart(std::span<const Correspondence> c, std::span<const int> members,
                const Pose3& static_motion, const MotionScanOptions& o, Pose3* own_motion,
                double* gain_chi2) {
  if (gain_chi2) *gain_chi2 = 0;
  if (int(members.size()) < o.min_points ||
      !FitStaticMotion(c, members, o.inlier_chi2, own_motion)) {
    return false;
  }
  const double gain = CappedCost(c, members, static_motion, o.residual_cap_chi2) -
                      CappedCost(c, members, *own_motion, o.residual_cap_chi2);
  if (gain_chi2) *gain_chi2 = gain;
  const double penalty = o.penalty_per_parameter * 6 * std::log(double(members.size()));
  return gain > std::max(penalty, o.min_gain_chi2);
}

std::vector<ScannedMover> ScanForMovers(std::span<const Correspondence> c,
                                        std::span<const int> candidates, const Pose3& static_motion,
                                        const MotionScanOptions& o) {
  CheckOptions(o, "motion scan options");
  Cloud cloud;
  std::vector<int> usable;  // cloud index -> correspondence index
  for (int i : candidates) {
    if (i < 0 || i >= int(c.size())) throw std::invalid_argument("ScanForMovers: bad index");
    if (NormalisedResidual2(c[i], static_motion) <= o.residual_cap_chi2) {
      usable.push_back(i);
      cloud.points.push_back(c[i].to);
    }
  }
  if (usable.empty()) return {};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const Eigen::Matrix3d& rotation = static_motion.linear();
  std::vector<Eigen::Matrix3d> information(usable.size());
  std::vector<Vec3> weighted(usable.size());  // information times the offset
  for (size_t k = 0; k < usable.size(); ++k) {
    const Correspondence& ck = c[usable[k]];
    information[k] = CorrespondenceInformation(ck, rotation);
    weighted[k] = information[k] * (ck.to - static_motion * ck.from);
  }
  // The shift test: the least-squares common offset of a neighbourhood and its chi-square.
  std::vector<char> flagged(usable.size(), 0);
  std::vector<std::vector<int>> neighbours(usable.size());
  for (size_t k = 0; k < usable.size(); ++k) {
    const Vec3& at = cloud.points[k];
    neighbours[k] = Within(tree, at, o.neighbour_radius_m + o.neighbour_radius_per_m * at.norm());
    if (int(neighbours[k].size()) < o.min_neighbours) continue;
    Eigen::Matrix3d sum_information = Eigen::Matrix3d::Zero();
    Vec3 sum_weighted = Vec3::Zero();
    for (int j : neighbours[k]) sum_information += information[j], sum_weighted += weighted[j];
    const double chi2 = sum_weighted.dot(sum_information.ldlt().solve(sum_weighted));
    flagged[k] = chi2 > o.shift_chi2;
  }
  // Flagged points within each other's neighbourhoods form one group.
  std::vector<int> parent(usable.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t k = 0; k < usable.size(); ++k) {
    if (!flagged[k]) continue;
    for (int j : neighbours[k]) {
      if (flagged[j]) parent[Root(parent, int(k))] = Root(parent, j);
    }
  }
  std::map<int, std::vector<int>> groups;
  for (size_t k = 0; k < usable.size(); ++k) {
    if (flagged[k]) groups[Root(parent, int(k))].push_back(usable[k]);
  }
  std::vector<ScannedMover> movers;
  for (auto& [root, members] : groups) {
    if (int(members.size()) < o.min_points || Extent(c, members) > o.max_extent_m) continue;
    ScannedMover mover;
    mover.members = std::move(members);
    if (!MovesApart(c, mover.members, static_motion, o, &mover.motion)) continue;
    // Static points at the group's border share the test of their neighbourhood: keep only the
    // points its own motion explains better than the static one.
    std::erase_if(mover.members, [&](int i) {
      return NormalisedResidual2(c[i], mover.motion) >= NormalisedResidual2(c[i], static_motion);
    });
    if (!MovesApart(c, mover.members, static_motion, o, &mover.motion, &mover.gain_chi2)) continue;
    movers.push_back(std::move(mover));
  }
  std::sort(movers.begin(), movers.end(), [](const ScannedMover& a, const ScannedMover& b) {
    return a.members.size() > b.members.size();
  });
  return movers;
}

std::vector<int> GrowMover(std::span<const Correspondence> c, std::span<const int> mover_points,
                           std::span<const int> candidates, const Pose3& mover_motion,
                           const Pose3& static_motion, const MotionScanOptions& o) {
  CheckOptions(o, "motion scan options");
  std::vector<int> fitting;  // candidates the mover's motion explains clearly better
  for (int i : candidates) {
    if (i < 0 || i >= int(c.size())) throw std::invalid_argument("GrowMover: bad index");
    const double own = NormalisedResidual2(c[i], mover_motion);
    if (own <= o.inlier_chi2 &&
        NormalisedResidual2(c[i], static_motion) - own >= o.grow_margin_chi2) {
      fitting.push_back(i);
    }
  }
  std::vector<int> grown, frontier(mover_points.begin(), mover_points.end());
  std::vector<char> joined(fitting.size(), 0);
  for (int round = 0; round < o.grow_rounds && !frontier.empty(); ++round) {
    std::vector<int> next;
    for (size_t k = 0; k < fitting.size(); ++k) {
      if (joined[k]) continue;
      const Vec3& at = c[fitting[k]].to;
      const double radius = o.neighbour_radius_m + o.neighbour_radius_per_m * at.norm();
      for (int m : frontier) {
        if ((c[m].to - at).squaredNorm() <= radius * radius) {
          joined[k] = 1, next.push_back(fitting[k]);
          break;
        }
      }
    }
    grown.insert(grown.end(), next.begin(), next.end());
    frontier = std::move(next);
  }
  std::sort(grown.begin(), grown.end());
  return grown;
}

std::vector<int> ShedStatic(std::span<const Correspondence> c, std::span<const int> mover_points,
                            const Pose3& mover_motion, const Pose3& static_motion,
                            const MotionScanOptions& o) {
  CheckOptions(o, "motion scan options");
  std::vector<int> shed;
  if (o.shed_margin_chi2 == 0) return shed;
  for (int i : mover_points) {
    if (i < 0 || i >= int(c.size())) throw std::invalid_argument("ShedStatic: bad index");
    const double fixed = NormalisedResidual2(c[i], static_motion);
    if (fixed <= o.inlier_chi2 &&
        NormalisedResidual2(c[i], mover_motion) - fixed >= o.shed_margin_chi2) {
      shed.push_back(i);
    }
  }
  std::sort(shed.begin(), shed.end());
  return shed;
}

bool FitStaticMotion(std::span<const Correspondence> c, std::span<const int> static_points,
                     double inlier_chi2, Pose3* motion) {
  if (!FitRigidMotion(c, static_points, motion)) return false;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> inliers;
    for (int i : static_points) {
      if (NormalisedResidual2(c[i], *motion) <= inlier_chi2) inliers.push_back(i);
    }
    Pose3 refit;
    if (!FitRigidMotion(c, inliers, &refit)) return pass > 0;
    *motion = refit;
  }
  return true;
}

}  // namespace mmvo
