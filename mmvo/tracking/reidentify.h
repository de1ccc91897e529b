// Recognising a mover that comes back: when a new motion appears, its features are matched by
// appearance against the last features of the movers lost lately (out of view behind a corner,
// hidden by another body). A good enough match continues the old label instead of starting a
// new one, so the mover keeps its identity over the sequence.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mmvo/frontend/descriptor.h"

namespace mmvo {

struct ReidOptions {
  int recall_keyframes = 60;  // a mover lost at most this many key frames ago may come back
  int max_hamming = 50;       // a match is at most this descriptor distance [bits of 256]
  double ratio = 0.8;         // and below this share of the second best in the same mover
  int min_matches = 12;       // a mover comes back with at least this many matches [count]
  double min_share = 0.15;    // which are at least this share of the new motion's features
  std::string Check() const;  // empty when valid
};

// A mover's look: the descriptors of its features in the last key frame that had enough.
struct Appearance {
  int keyframe = 0;
  std::vector<Descriptor> descriptors;
};

// The label among `lost` whose appearance `features` match best, when the match is good
// enough; -1 otherwise. Ties go to the lower label.
int Reidentify(const std::vector<Descriptor>& features, const std::map<int, Appearance>& lost,
               const ReidOptions& options);

}  // namespace mmvo
