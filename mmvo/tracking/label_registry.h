// The persistent motion labels of a sequence: 0 is the static world, new motions get 1, 2, ...
// (an id is never reused), and a label that no key frame has carried for a while retires, so a
// mover that leaves and comes back later is a new label rather than a wrong match. A new label
// is a candidate until a later key frame confirms it (or rejects it: it retires at once).
#pragma once

#include <map>
#include <vector>

namespace mmvo {

struct LabelStats {
  int first_frame = -1;       // first frame a feature carried it
  int last_frame = -1;        // last frame a feature carried it
  int keyframes = 0;          // key frames with features of it
  long points = 0;            // features carrying it, summed over the frames
  int last_keyframe = -1;     // index of the last key frame with features of it
  int created_keyframe = -1;  // index of the key frame that started it
  bool confirmed = false;     // a later key frame confirmed it (the static label always is)
  bool retired = false;
  bool rejected = false;  // retired as a candidate that was no motion
};

class LabelRegistry {
 public:
  static constexpr int kStatic = 0;
  static constexpr int kNoLabel = -1;  // a feature whose motion is not known

  // A label not carried by `retire_after_keyframes` key frames in a row retires (the static
  // label never does).
  explicit LabelRegistry(int retire_after_keyframes);

  // A new candidate label, started in key frame `keyframe`.
  int Create(int keyframe);
  bool IsLive(int label) const;
  bool IsCandidate(int label) const;  // live and not confirmed yet
  // Live candidates started before key frame `keyframe`, ascending.
  std::vector<int> CandidatesBefore(int keyframe) const;
  void Confirm(int label);
  void Reject(int label);  // a candidate that was not a motion: retired at once
  // A confirmed label that retired comes back (its mover was recognised again).
  void Revive(int label);
  std::vector<int> Live() const;  // ascending, the static label first

  // Counts the features of a frame per label (negative labels, "no label", are ignored).
  void ObserveFrame(int frame, const std::vector<int>& labels, int keyframe_or_minus1);
  // Retires the labels no key frame has carried since key frame `keyframe` -
  // retire_after_keyframes.
  void RetireUnseen(int keyframe);

  const std::map<int, LabelStats>& stats() const { return stats_; }

 private:
  int retire_after_;
  int next_label_ = kStatic + 1;
  std::map<int, LabelStats> stats_;
};

}  // namespace mmvo
