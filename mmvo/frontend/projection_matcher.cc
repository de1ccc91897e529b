#include "mmvo/frontend/projection_matcher.h"

#include <climits>
#include <cmath>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string ProjectionMatchOptions::Check() const {
  if (!(radius_px > 0)) return "radius_px must be > 0";
  if (max_hamming < 0 || max_hamming > 256) return "max_hamming must be in [0, 256]";
  if (!(ratio > 0 && ratio <= 1)) return "ratio must be in (0, 1]";
  return "";
}

std::vector<int> MatchByProjection(const StereoFrame& frame,
                                   const std::vector<ProjectedPoint>& points,
                                   const ProjectionMatchOptions& o,
                                   const std::vector<uint8_t>* usable) {
  CheckOptions(o, "matching");
  if (usable && usable->size() != frame.features.size()) {
    throw std::invalid_argument("MatchByProjection: one usable flag per feature expected");
  }
  std::vector<int> match(points.size(), -1);
  std::vector<int> owner(frame.features.size(), -1);  // point holding each feature
  std::vector<int> owner_distance(frame.features.size(), INT_MAX);
  std::vector<int> candidates;
  for (int p = 0; p < int(points.size()); ++p) {
    frame.grid.Query(points[p].pixel, o.radius_px, frame.features, &candidates);
    int best = -1, best_distance = INT_MAX, second_distance = INT_MAX;
    for (int i : candidates) {
      if (usable && !(*usable)[i]) continue;
      const FrameFeature& f = frame.features[i];
      if (points[p].u_right >= 0 && f.HasStereo() &&
          std::abs(f.u_right - points[p].u_right) > o.radius_px) {
        continue;
      }
      const int distance = HammingDistance(points[p].descriptor, f.descriptor);
      if (distance < best_distance) {
        second_distance = best_distance;
        best_distance = distance, best = i;
      } else if (distance < second_distance) {
        second_distance = distance;
      }
    }
    if (best < 0 || best_distance > o.max_hamming) continue;
    if (second_distance != INT_MAX && best_distance >= o.ratio * second_distance) continue;
    if (best_distance >= owner_distance[best]) continue;
    if (owner[best] >= 0) match[owner[best]] = -1;
    owner[best] = p, owner_distance[best] = best_distance, match[p] = best;
  }
  return match;
}

}  // namespace mmvo
