// Recognising a mover that comes back: when a new motion appears, its features are matched by
// appearance against the last features of the movers lost lately (out of view behind a corner,
// hidden by another body). A good enough match continues the old label instead of starting a
// new one, so the mover keeps its identity over the sequence.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mmvo/frontend/descriptor.h"
#include "mmvo/geometry/pose.h"

namespace mmvo {

struct ReidOptions {
  int recall_keyframes = 60;  // a mover lost at most this many key frames ago may come back
  int max_hamming = 50;       // a match is at most this descriptor distance [bits of 256]
  double ratio = 0.8;         // and below this share of the second best in the same mover
  int min_matches = 12;       // a mover comes back with at least this many matches [count]
  double min_share = 0.15;    // which are at least this share of the new motion's features
  // A mover comes back seen from elsewhere (BRIEF does not match across large changes of
  // scale): its looks of several key frames are kept, the newest and older ones at least
  // look_spacing_keyframes apart, at most max_looks.
  int look_spacing_keyframes = 5;  // [key frames]
  int max_looks = 8;               // [count]
  // A new motion whose points are centred within this of where a lost mover was last seen
  // (carried into the current camera by the robot's own motion), plus that mover's radius,
  // continues its label when no look matches: a spinning box shows other faces, a far one too
  // few features to match [m].
  double max_position_gap_m = 0.75;
  // The gap grows with the time the mover has been lost: it may have gone on at up to this
  // speed, round a corner the robot has yet to turn (a person walks 1.4 m/s) [m/s].
  double max_mover_speed_mps = 1.5;
  std::string Check() const;  // empty when valid
};

// A mover's appearance: the descriptors of its features in some key frames that had enough
// of them, newest first.
struct Appearance {
  int keyframe = 0;  // the last key frame it was seen in
  std::vector<std::vector<Descriptor>> looks;
  std::vector<int> look_keyframes;  // the key frame of each look
};

// Adds the look of key frame `keyframe` (not older than the appearance's) and thins the older
// ones as the options say.
void AddLook(int keyframe, std::vector<Descriptor> look, const ReidOptions& options,
             Appearance* appearance);

// The label among `lost` whose appearance `features` match best (its best look), when the
// match is good enough; -1 otherwise. Ties go to the lower label.
int Reidentify(const std::vector<Descriptor>& features, const std::map<int, Appearance>& lost,
               const ReidOptions& options);

// Where a lost mover was last seen, in the current camera's frame.
struct Sighting {
  int label = -1;
  Vec3 centroid = Vec3::Zero();  // centre of its points [m]
  double radius_m = 0;           // half the diagonal of their box [m]
  double lost_s = 0;             // time since it was last seen [s]
};

// The label among `sightings` whose centre is within its radius plus its reach of `centroid`
// (options.max_position_gap_m plus options.max_mover_speed_mps times the time it has been
// lost), the nearest in units of that reach; -1 if none.
int ReidentifyByPosition(const Vec3& centroid, const std::vector<Sighting>& sightings,
                         const ReidOptions& options);

}  // namespace mmvo
