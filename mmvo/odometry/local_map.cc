#include "mmvo/odometry/local_map.h"

#include <algorithm>
#include <unordered_map>

namespace mmvo {

std::string LocalMapOptions::Check() const {
  if (window_keyframes < 2) return "window_keyframes must be >= 2";
  if (retained_keyframes < window_keyframes) {
    return "retained_keyframes must be >= window_keyframes";
  }
  if (!(min_depth_m > 0) || !(max_depth_m > min_depth_m)) {
    return "depths must satisfy 0 < min_depth_m < max_depth_m";
  }
  if (!(min_found_ratio >= 0 && min_found_ratio <= 1)) return "min_found_ratio must be in [0, 1]";
  if (min_visible_for_ratio < 1) return "min_visible_for_ratio must be >= 1";
  if (max_fixed_observations < 0) return "max_fixed_observations must be >= 0";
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
  while (int(keyframes_.size()) > options_.retained_keyframes) DropOldestKeyFrame();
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

Pose3 LocalMap::Optimize(const StereoRig& rig, const BundleAdjustmentOptions& options,
                         const PosePrior* newest_prior) {
  const int count = int(keyframes_.size());
  const int first_free = std::max(0, count - options_.window_keyframes);
  // Points of the window's key frames; their observations from older key frames tie the
  // window to the fixed past.
  LocalBundle bundle;
  std::unordered_map<int, int> bundle_index;  // map point id -> index in bundle.points_ref
  for (int c = first_free; c < count; ++c) {
    for (const KeyFrameObservation& obs : keyframes_[c].observations) {
      if (bundle_index.emplace(obs.point, int(bundle.points_ref.size())).second) {
        bundle.points_ref.push_back(points_.at(obs.point).position_ref);
      }
    }
  }
  std::vector<std::vector<int>> slot(count);  // observation -> bundle observation, or -1
  std::vector<int> fixed_used(bundle.points_ref.size(), 0);
  const int fixed_cap = options_.max_fixed_observations;
  for (int c = 0; c < count; ++c) {
    bundle.cam_from_ref.push_back(keyframes_[c].cam_from_ref);
    // The oldest pose holds the gauge while the map is younger than the window.
    const bool fixed = c < first_free || c == 0;
    bundle.fixed.push_back(fixed);
    for (const KeyFrameObservation& obs : keyframes_[c].observations) {
      const auto it = bundle_index.find(obs.point);
      // Of the fixed key frames, the oldest few per point anchor it (the longest baseline);
      // more add cost, not much constraint.
      const bool take = it != bundle_index.end() &&
                        (c >= first_free || fixed_cap == 0 || fixed_used[it->second] < fixed_cap);
      slot[c].push_back(take ? int(bundle.observations.size()) : -1);
      if (!take) continue;
      if (c < first_free) ++fixed_used[it->second];
      bundle.observations.push_back({c, it->second, obs.measurement});
    }
  }
  if (newest_prior) bundle.prior_camera = count - 1, bundle.prior = *newest_prior;
  if (count >= 2) {
    const std::vector<bool> inlier = OptimizeLocalBundle(rig, options, &bundle);
    for (int c = 0; c < count; ++c) {
      keyframes_[c].cam_from_ref = bundle.cam_from_ref[c];
      std::vector<KeyFrameObservation> kept;
      for (size_t k = 0; k < keyframes_[c].observations.size(); ++k) {
        const KeyFrameObservation& obs = keyframes_[c].observations[k];
        if (slot[c][k] < 0 || inlier[slot[c][k]]) {
          kept.push_back(obs);
        } else {
          RemoveObservation(obs.point);
        }
      }
      keyframes_[c].observations = std::move(kept);
    }
    for (const auto& [id, index] : bundle_index) {
      if (auto it = points_.find(id); it != points_.end()) {
        it->second.position_ref = bundle.points_ref[index];
      }
    }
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
