#include "mmvo/tracking/reidentify.h"

#include <algorithm>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

// Features of `features` whose best match in `look` passes the distance and ratio tests.
int Matches(const std::vector<Descriptor>& features, const std::vector<Descriptor>& look,
            const ReidOptions& o) {
  int matched = 0;
  for (const Descriptor& d : features) {
    int best = 1 << 30, second = 1 << 30;
    for (const Descriptor& e : look) {
      const int distance = HammingDistance(d, e);
      if (distance < best) {
        second = best, best = distance;
      } else if (distance < second) {
        second = distance;
      }
    }
    matched += best <= o.max_hamming && best < o.ratio * second;
  }
  return matched;
}

}  // namespace

std::string ReidOptions::Check() const {
  if (recall_keyframes < 0) return "recall_keyframes must be >= 0";
  if (max_hamming < 0 || !(ratio > 0 && ratio <= 1)) return "max_hamming >= 0, ratio in (0, 1]";
  if (min_matches < 1) return "min_matches must be >= 1";
  if (!(min_share >= 0 && min_share <= 1)) return "min_share must be in [0, 1]";
  if (!(max_position_gap_m >= 0)) return "max_position_gap_m must be >= 0";
  if (!(max_mover_speed_mps >= 0)) return "max_mover_speed_mps must be >= 0";
  if (look_spacing_keyframes < 1 || max_looks < 1) {
    return "look_spacing_keyframes and max_looks must be >= 1";
  }
  return "";
}

void AddLook(int keyframe, std::vector<Descriptor> look, const ReidOptions& o, Appearance* a) {
  a->keyframe = keyframe;
  a->looks.insert(a->looks.begin(), std::move(look));
  a->look_keyframes.insert(a->look_keyframes.begin(), keyframe);
  // The newest look is always kept; the one before it stays only if it is at least the
  // spacing newer than the next older one, so the older looks are spread over the mover's
  // life.
  if (a->looks.size() >= 3 &&
      a->look_keyframes[1] - a->look_keyframes[2] < o.look_spacing_keyframes) {
    a->looks.erase(a->looks.begin() + 1);
    a->look_keyframes.erase(a->look_keyframes.begin() + 1);
  }
  if (int(a->looks.size()) > o.max_looks) a->looks.pop_back(), a->look_keyframes.pop_back();
}

int Reidentify(const std::vector<Descriptor>& features, const std::map<int, Appearance>& lost,
               const ReidOptions& o) {
  CheckOptions(o, "re-identification options");
  int best = -1, best_matches = 0;
  for (const auto& [label, look] : lost) {
    int matched = 0;
    for (const std::vector<Descriptor>& one : look.looks) {
      matched = std::max(matched, Matches(features, one, o));
    }
    if (matched > best_matches) best = label, best_matches = matched;
  }
  const bool enough =
      best_matches >= o.min_matches && best_matches >= o.min_share * double(features.size());
  return enough ? best : -1;
}

int ReidentifyByPosition(const Vec3& centroid, const std::vector<Sighting>& sightings,
                         const ReidOptions& o) {
  CheckOptions(o, "re-identification options");
  int best = -1;
  double best_share = 0;  // the gap over the reach
  for (const Sighting& s : sightings) {
    if (!(s.lost_s >= 0)) throw std::invalid_argument("a sighting's lost_s must be >= 0");
    const double reach = o.max_position_gap_m + o.max_mover_speed_mps * s.lost_s;
    const double gap = (s.centroid - centroid).norm() - s.radius_m;
    if (gap > reach) continue;
    const double share = reach > 0 ? gap / reach : 0;
    if (best < 0 || share < best_share) best = s.label, best_share = share;
  }
  return best;
}

}  // namespace mmvo
