#include "mmvo/conversion/object_tracker.h"

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string ObjectTrackerOptions::Check() const {
  if (std::string e = track.Check(); !e.empty()) return "track: " + e;
  if (origin != "box_centre" && origin != "surface_centroid") {
    return "origin must be box_centre or surface_centroid";
  }
  if (update != "offline" && update != "online") return "update must be offline or online";
  if (max_live_objects < 1) return "max_live_objects must be >= 1";
  return "";
}

ObjectTracker::ObjectTracker(const StereoRig& rig, const ObjectTrackerOptions& options)
    : rig_(rig), options_(options) {
  CheckOptions(options, "object tracker options");
}

void ObjectTracker::Process(const StereoFrame& frame, const std::vector<int>& labels,
                            const std::set<int>& live, const Pose3& world_from_cam,
                            const std::optional<GroundPlane>& floor_in_cam) {
  if (labels.size() != frame.features.size()) {
    throw std::invalid_argument("ObjectTracker::Process: one label per feature expected");
  }
  // A label starts its track at the first frame that shows it, while fewer than
  // max_live_objects tracks are live.
  int live_tracks = 0;
  for (const auto& [label, track] : tracks_) live_tracks += live.count(label) ? 1 : 0;
  for (int label : labels) {
    if (label <= 0 || !live.count(label) || tracks_.count(label) || dropped_.count(label)) {
      continue;
    }
    if (live_tracks >= options_.max_live_objects) {
      dropped_.emplace(label, frame.index);
      continue;
    }
    tracks_.emplace(label, std::make_unique<ObjectTrack>(rig_, options_.track));
    ++live_tracks;
  }
  std::vector<uint8_t> usable(labels.size());
  for (auto& [label, track] : tracks_) {
    if (!live.count(label)) continue;
    for (size_t f = 0; f < labels.size(); ++f) usable[f] = labels[f] == label;
    track->Track(frame, usable, world_from_cam, floor_in_cam);
  }
}

std::map<int, Trajectory> ObjectTracker::Trajectories(OriginMethod method, bool online) const {
  std::map<int, Trajectory> out;
  for (const auto& [label, track] : tracks_) {
    if (track->stats().tracked > 0) out[label] = track->Poses(method, online);
  }
  return out;
}

}  // namespace mmvo
