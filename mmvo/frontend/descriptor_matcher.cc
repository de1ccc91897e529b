#include "mmvo/frontend/descriptor_matcher.h"

#include <algorithm>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

// The index of the best stereo feature of `to` for feature `i` of `from`, or -1 when it fails
// a gate. Ties keep the lower index. The descriptor distances are most of matching's time: a
// clone for CPUs with POPCNT counts bits in one instruction (the build targets plain x86-64,
// where std::popcount is a library call); the loader picks the clone the CPU runs.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("popcnt", "default")))
#endif
int BestMatch(const StereoFrame& from, int i, const StereoFrame& to,
              const DescriptorMatchOptions& o, const std::vector<uint8_t>* to_usable) {
  const FrameFeature& feature = from.features[i];
  int best = -1, best_distance = 1 << 30, second_distance = 1 << 30;
  const double max_flow2 = o.max_flow_px * o.max_flow_px;
  auto consider = [&](int j) {
    const FrameFeature& candidate = to.features[j];
    if (!candidate.HasStereo() || (to_usable && !(*to_usable)[j])) return;
    if ((candidate.pixel - feature.pixel).squaredNorm() > max_flow2) return;
    const int d = HammingDistance(feature.descriptor, candidate.descriptor);
    if (d < best_distance || (d == best_distance && j < best)) {
      second_distance = best_distance, best_distance = d, best = j;
    } else if (d < second_distance) {
      second_distance = d;
    }
  };
  // The grid narrows the search to the flow window; a frame built without one is searched whole.
  if (to.grid.Covers(to.features)) {
    to.grid.ForEachNear(feature.pixel, o.max_flow_px, consider);
  } else {
    for (int j = 0; j < int(to.features.size()); ++j) consider(j);
  }
  const bool good =
      best >= 0 && best_distance <= o.max_hamming && best_distance < o.ratio * second_distance;
  return good ? best : -1;
}

}  // namespace

std::string DescriptorMatchOptions::Check() const {
  if (max_hamming < 0) return "max_hamming must be >= 0";
  if (!(ratio > 0 && ratio <= 1)) return "ratio must be in (0, 1]";
  if (!(max_flow_px > 0)) return "max_flow_px must be > 0";
  return "";
}

std::vector<FeatureMatch> MatchFeatures(const StereoFrame& from, const StereoFrame& to,
                                        const DescriptorMatchOptions& o,
                                        const std::vector<uint8_t>* from_usable,
                                        const std::vector<uint8_t>* to_usable) {
  CheckOptions(o, "MatchFeatures");
  if ((from_usable && from_usable->size() != from.features.size()) ||
      (to_usable && to_usable->size() != to.features.size())) {
    throw std::invalid_argument("MatchFeatures: one usable flag per feature expected");
  }
  std::vector<FeatureMatch> matches;
  for (int i = 0; i < int(from.features.size()); ++i) {
    if (!from.features[i].HasStereo() || (from_usable && !(*from_usable)[i])) continue;
    const int j = BestMatch(from, i, to, o, to_usable);
    if (j >= 0 && BestMatch(to, j, from, o, from_usable) == i) matches.push_back({i, j});
  }
  return matches;
}

std::vector<FeatureMatch> MatchFeaturesGuided(const StereoFrame& from, const StereoFrame& to,
                                              const StereoRig& rig, const Pose3& to_from_from,
                                              const ProjectionMatchOptions& guided,
                                              const DescriptorMatchOptions& options) {
  CheckOptions(options, "MatchFeatures");
  std::vector<ProjectedPoint> projected;
  std::vector<int> projected_feature;
  for (int i = 0; i < int(from.features.size()); ++i) {
    const FrameFeature& f = from.features[i];
    if (!f.HasStereo()) continue;
    const Vec3 moved = to_from_from * f.point_cam;
    if (!(moved.z() > 0)) continue;
    const Vec2 pixel = rig.left.Project(moved);
    projected.push_back({pixel, pixel.x() - rig.Disparity(moved.z()), f.descriptor});
    projected_feature.push_back(i);
  }
  std::vector<uint8_t> to_stereo(to.features.size());
  for (size_t j = 0; j < to.features.size(); ++j) to_stereo[j] = to.features[j].HasStereo();
  const std::vector<int> found = MatchByProjection(to, projected, guided, &to_stereo);
  std::vector<uint8_t> from_left(from.features.size(), 1), to_left = to_stereo;
  std::vector<FeatureMatch> matches;
  for (size_t p = 0; p < projected.size(); ++p) {
    if (found[p] < 0) continue;
    matches.push_back({projected_feature[p], found[p]});
    from_left[projected_feature[p]] = 0, to_left[found[p]] = 0;
  }
  for (const FeatureMatch& m : MatchFeatures(from, to, options, &from_left, &to_left)) {
    matches.push_back(m);
  }
  std::sort(matches.begin(), matches.end(),
            [](const FeatureMatch& a, const FeatureMatch& b) { return a.from < b.from; });
  return matches;
}

}  // namespace mmvo
