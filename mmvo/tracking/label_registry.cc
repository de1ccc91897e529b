#include "mmvo/tracking/label_registry.h"

#include <stdexcept>
#include <string>

namespace mmvo {

LabelRegistry::LabelRegistry(int retire_after_keyframes) : retire_after_(retire_after_keyframes) {
  if (retire_after_keyframes < 1) {
    throw std::invalid_argument("LabelRegistry: retire_after_keyframes must be >= 1, got " +
                                std::to_string(retire_after_keyframes));
  }
  stats_[kStatic].confirmed = true;
}

int LabelRegistry::Create(int keyframe) {
  const int label = next_label_++;
  stats_[label].last_keyframe = keyframe;
  stats_[label].created_keyframe = keyframe;
  return label;
}

bool LabelRegistry::IsCandidate(int label) const {
  return IsLive(label) && !stats_.at(label).confirmed;
}

std::vector<int> LabelRegistry::CandidatesBefore(int keyframe) const {
  std::vector<int> candidates;
  for (const auto& [label, s] : stats_) {
    if (!s.retired && !s.confirmed && s.created_keyframe < keyframe) candidates.push_back(label);
  }
  return candidates;
}

void LabelRegistry::Confirm(int label) {
  if (!IsLive(label)) throw std::logic_error("LabelRegistry: confirming a label not live");
  stats_.at(label).confirmed = true;
}

void LabelRegistry::Reject(int label) {
  if (!IsCandidate(label)) throw std::logic_error("LabelRegistry: rejecting a non-candidate");
  stats_.at(label).retired = true;
  stats_.at(label).rejected = true;
}

void LabelRegistry::Revive(int label) {
  const auto it = stats_.find(label);
  if (it == stats_.end() || !it->second.confirmed || it->second.rejected) {
    throw std::logic_error("LabelRegistry: only a confirmed label can come back");
  }
  it->second.retired = false;
}

bool LabelRegistry::IsLive(int label) const {
  const auto it = stats_.find(label);
  return it != stats_.end() && !it->second.retired;
}

std::vector<int> LabelRegistry::Live() const {
  std::vector<int> live;
  for (const auto& [label, s] : stats_) {
    if (!s.retired) live.push_back(label);
  }
  return live;
}

void LabelRegistry::ObserveFrame(int frame, const std::vector<int>& labels,
                                 int keyframe_or_minus1) {
  std::map<int, int> counts;
  for (int label : labels) {
    if (label >= 0) ++counts[label];
  }
  for (const auto& [label, count] : counts) {
    LabelStats& s = stats_[label];
    if (s.retired) {
      throw std::logic_error("LabelRegistry: retired label " + std::to_string(label) + " seen");
    }
    if (s.first_frame < 0) s.first_frame = frame;
    s.last_frame = frame;
    s.points += count;
    if (keyframe_or_minus1 >= 0) {
      ++s.keyframes;
      s.last_keyframe = keyframe_or_minus1;
    }
  }
}

void LabelRegistry::RetireUnseen(int keyframe) {
  for (auto& [label, s] : stats_) {
    if (label != kStatic && !s.retired && keyframe - s.last_keyframe >= retire_after_) {
      s.retired = true;
    }
  }
}

}  // namespace mmvo
