// The local map of one tracked rigid body: the latest key frames and the 3D points they
// observe, in the body's reference frame. Points live while a retained key frame observes
// them (visual odometry: no global map, no loop closure). Local bundle adjustment refines the
// newest key frames and their points, with the older key frames that see those points fixed.
#pragma once

#include <deque>
#include <map>
#include <vector>

#include "mmvo/frontend/stereo_frame.h"
#include "mmvo/odometry/bundle_adjustment.h"

namespace mmvo {

struct MapPoint {
  Vec3 position_ref;         // in the body's reference frame [m]
  Descriptor descriptor;     // appearance at the latest key-frame observation
  int created_keyframe = 0;  // id of the key frame that triangulated it
  int observations = 0;      // window key frames observing it
  int visible = 0;           // frames it was predicted inside the image
  int found = 0;             // frames it was matched and kept as an inlier
};

struct KeyFrameObservation {
  int point = 0;  // map point id
  Measurement measurement;
};

struct KeyFrame {
  int id = 0;
  int frame_index = 0;
  Pose3 cam_from_ref = Pose3::Identity();
  std::vector<KeyFrameObservation> observations;
};

// One matched feature of the current frame (the inputs of a new key frame).
struct TrackedFeature {
  int feature = 0;  // index into the frame's features
  int point = 0;    // map point id
};

struct LocalMapOptions {
  int window_keyframes = 6;        // newest key frames whose poses local BA refines
  int retained_keyframes = 30;     // key frames kept (the older ones fixed in local BA); their
                                   // points stay in the map, so long tracks anchor the pose
  double min_depth_m = 0.3;        // nearest new point [m]
  double max_depth_m = 25.0;       // farthest new point [m] (disparity about 1.7 px)
  double min_found_ratio = 0.25;   // culled below this share of frames found / visible
  int min_visible_for_ratio = 8;   // the found ratio is judged after this many predictions
  int max_fixed_observations = 4;  // per point, observations from fixed key frames in local
                                   // BA (the oldest ones); 0 = all
  std::string Check() const;
};

class LocalMap {
 public:
  explicit LocalMap(const LocalMapOptions& options) : options_(options) {}
  void Clear();
  bool empty() const { return keyframes_.empty(); }
  const std::map<int, MapPoint>& points() const { return points_; }
  std::map<int, MapPoint>& mutable_points() { return points_; }
  const std::deque<KeyFrame>& keyframes() const { return keyframes_; }
  const KeyFrame& last_keyframe() const { return keyframes_.back(); }

  // Adds a key frame at cam_from_ref: observations of the tracked points, plus new points from
  // the stereo features not tracked. Drops the oldest key frame beyond retained_keyframes.
  void AddKeyFrame(const StereoFrame& frame, const Pose3& cam_from_ref,
                   const std::vector<TrackedFeature>& tracked,
                   const std::vector<uint8_t>& usable_feature);
  // Local bundle adjustment over the window (older key frames fixed), then removes outlier
  // observations and culls weak points. Returns the newest key frame's refined pose.
  // `newest_prior` (optional): a prior on the newest key frame's pose.
  Pose3 Optimize(const StereoRig& rig, const BundleAdjustmentOptions& options,
                 const PosePrior* newest_prior = nullptr);

 private:
  void DropOldestKeyFrame();
  void RemoveObservation(int point);
  void CullPoints();

  LocalMapOptions options_;
  std::deque<KeyFrame> keyframes_;
  std::map<int, MapPoint> points_;  // ordered: the same run gives the same bytes
  int next_point_id_ = 0;
  int next_keyframe_id_ = 0;
};

}  // namespace mmvo
