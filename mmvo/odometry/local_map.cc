#include "mmvo/odometry/local_map.h"

#include <algorithm>
#include <unordered_map>

namespace mmvo {

std::string LocalMapOptions::Check() const {
  if (window_keyframes < 2) return "window_keyframes must be >= 2";
  if (!(min_depth_m > 0) || !(max_depth_m > min_depth_m)) {
    return "depths must satisfy 0 < min_depth_m < max_depth_m";
  }
  if (!(min_found_ratio >= 0 && min_found_ratio <= 1)) return "min_found_ratio must be in [0, 1]";
  if (min_visible_for_ratio < 1) return "min_visible_for_ratio must be >= 1";
  return "";
}

void LocalMap::Clear() {
  keyframes_.clear();
  points_.clear();
}

void LocalMap::AddKeyFrame(const StereoFrame& frame, const Pose3& cam_from_ref,
                           const std::vector<TrackedFeature>& tracked,
                           const std::vector<uint8_t>& usable_feature) {
  KeyFrame kf;
  kf.id = next_keyframe_id_++;
  kf.frame_index = frame.index;
  kf.cam_from_ref = cam_from_ref;
  std::vector<uint8_t> is_tracked(frame.features.size(), 0);
  for (const TrackedFeature& t : tracked) {
    const FrameFeature& f = frame.features[t.feature];
    is_tracked[t.feature] = 1;
    MapPoint& point = points_.at(t.point);
    point.observations++;
    point.descriptor = f.descriptor;
    kf.observations.push_back({t.point, {f.pixel, f.u_right}});
  }
  const Pose3 ref_from_cam = cam_from_ref.inverse();
  for (size_t i = 0; i < frame.features.size(); ++i) {
    const FrameFeature& f = frame.features[i];
    if (is_tracked[i] || !usable_feature[i] || !f.HasStereo()) continue;
    const double z = f.point_cam.z();
    if (z < options_.min_depth_m || z > options_.max_depth_m) continue;
    const int id = next_point_id_++;
    points_[id] = {ref_from_cam * f.point_cam, f.descriptor, kf.id, 1, 0, 0};
    kf.observations.push_back({id, {f.pixel, f.u_right}});
  }
  keyframes_.push_back(std::move(kf));
  while (int(keyframes_.size()) > options_.window_keyframes) DropOldestKeyFrame();
}

void LocalMap::RemoveObservation(int point) {
  auto it = points_.find(point);
  if (it != points_.end() && --it->second.observations <= 0) points_.erase(it);
}

void LocalMap::DropOldestKeyFrame() {
  for (const KeyFrameObservation& obs : keyframes_.front().observations) {
    RemoveObservation(obs.point);
  }
  keyframes_.pop_front();
}

Pose3 LocalMap::Optimize(const StereoRig& rig, const BundleAdjustmentOptions& options) {
  LocalBundle bundle;
  std::unordered_map<int, int> bundle_index;  // map point id -> index in bundle.points_ref
  for (const auto& [id, point] : points_) {
    bundle_index[id] = int(bundle.points_ref.size());
    bundle.points_ref.push_back(point.position_ref);
  }
  for (size_t c = 0; c < keyframes_.size(); ++c) {
    bundle.cam_from_ref.push_back(keyframes_[c].cam_from_ref);
    bundle.fixed.push_back(c == 0);  // the oldest key frame holds the gauge
    for (const KeyFrameObservation& obs : keyframes_[c].observations) {
      bundle.observations.push_back({int(c), bundle_index.at(obs.point), obs.measurement});
    }
  }
  if (keyframes_.size() >= 2) {
    const std::vector<bool> inlier = OptimizeLocalBundle(rig, options, &bundle);
    size_t o = 0;
    for (size_t c = 0; c < keyframes_.size(); ++c) {
      keyframes_[c].cam_from_ref = bundle.cam_from_ref[c];
      std::vector<KeyFrameObservation> kept;
      for (const KeyFrameObservation& obs : keyframes_[c].observations) {
        if (inlier[o++]) {
          kept.push_back(obs);
        } else {
          RemoveObservation(obs.point);
        }
      }
      keyframes_[c].observations = std::move(kept);
    }
    for (auto& [id, point] : points_) point.position_ref = bundle.points_ref[bundle_index.at(id)];
  }
  CullPoints();
  return keyframes_.back().cam_from_ref;
}

void LocalMap::CullPoints() {
  std::vector<int> weak;
  const int newest = keyframes_.back().id;
  for (const auto& [id, point] : points_) {
    const bool rarely_found = point.visible >= options_.min_visible_for_ratio &&
                              point.found < options_.min_found_ratio * point.visible;
    // A point seen by one key frame only, two key frames after it was made, never got
    // confirmed from a second viewpoint.
    const bool unconfirmed = newest - point.created_keyframe >= 2 && point.observations < 2;
    if (rarely_found || unconfirmed) weak.push_back(id);
  }
  if (weak.empty()) return;
  for (int id : weak) points_.erase(id);
  for (KeyFrame& kf : keyframes_) {
    std::erase_if(kf.observations,
                  [&](const KeyFrameObservation& obs) { return !points_.count(obs.point); });
  }
}

}  // namespace mmvo
