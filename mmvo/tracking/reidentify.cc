#include "mmvo/tracking/reidentify.h"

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
  return "";
}

int Reidentify(const std::vector<Descriptor>& features, const std::map<int, Appearance>& lost,
               const ReidOptions& o) {
  CheckOptions(o, "re-identification options");
  int best = -1, best_matches = 0;
  for (const auto& [label, look] : lost) {
    const int matched = Matches(features, look.descriptors, o);
    if (matched > best_matches) best = label, best_matches = matched;
  }
  const bool enough =
      best_matches >= o.min_matches && best_matches >= o.min_share * double(features.size());
  return enough ? best : -1;
}

}  // namespace mmvo
