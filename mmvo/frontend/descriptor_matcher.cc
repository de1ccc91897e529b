#include "mmvo/frontend/descriptor_matcher.h"

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

// The index of the best stereo feature of `to` for feature `i` of `from`, or -1 when it fails
// a gate. Ties keep the lower index.
int BestMatch(const StereoFrame& from, int i, const StereoFrame& to,
              const DescriptorMatchOptions& o) {
  const FrameFeature& feature = from.features[i];
  int best = -1, best_distance = 1 << 30, second_distance = 1 << 30;
  for (int j = 0; j < int(to.features.size()); ++j) {
    const FrameFeature& candidate = to.features[j];
    if (!candidate.HasStereo()) continue;
    if ((candidate.pixel - feature.pixel).norm() > o.max_flow_px) continue;
    const int d = HammingDistance(feature.descriptor, candidate.descriptor);
    if (d < best_distance) {
      second_distance = best_distance, best_distance = d, best = j;
    } else if (d < second_distance) {
      second_distance = d;
    }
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
                                        const DescriptorMatchOptions& o) {
  CheckOptions(o, "MatchFeatures");
  std::vector<FeatureMatch> matches;
  for (int i = 0; i < int(from.features.size()); ++i) {
    if (!from.features[i].HasStereo()) continue;
    const int j = BestMatch(from, i, to, o);
    if (j >= 0 && BestMatch(to, j, from, o) == i) matches.push_back({i, j});
  }
  return matches;
}

}  // namespace mmvo
