#include "mmvo/conversion/object_tracker.h"

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string ObjectTrackerOptions::Check() const {
  if (std::string e = track.Check(); !e.empty()) return "track: " + e;
  if (origin != "box_centre" && origin != "surface_centroid") {
    return "origin must be box_centre or surface_centroid";
  }
  if (update != "offline" && update != "online") return "update must be offline or online";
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
  // A label starts its track at the first frame that shows it.
  for (int label : labels) {
    if (label > 0 && live.count(label) && !tracks_.count(label)) {
      tracks_.emplace(label, std::make_unique<ObjectTrack>(rig_, options_.track));
    }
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
