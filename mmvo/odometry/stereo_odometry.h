// Stereo visual odometry of the camera relative to one rigid body, in the manner of ORB-SLAM2
// without loop closure: the local map is projected with a constant-velocity prediction and
// matched, PnP with USAC gives a robust start, motion-only bundle adjustment refines the pose,
// key frames follow the paper's rule and a local bundle adjustment refines the window.
// One object tracks one rigid body; it holds no global or static state, so several run in one
// process (one per motion label in the multi-motion pipeline).
#pragma once

#include <string>
#include <vector>

#include "mmvo/frontend/projection_matcher.h"
#include "mmvo/odometry/local_map.h"
#include "mmvo/odometry/pnp.h"

namespace mmvo {

struct OdometryOptions {
  ProjectionMatchOptions match;        // search around the predicted projection
  double wide_radius_px = 40;          // second, wider search when the first finds too few [px]
  int min_matches_narrow = 80;         // fewer narrow matches trigger the wide search
  int min_inliers = 25;                // fewer pose inliers: tracking is lost
  PnpOptions pnp;                      // robust pose from the matches
  BundleAdjustmentOptions adjustment;  // motion-only and local bundle adjustment
  LocalMapOptions map;                 // key-frame window, new points, culling
  int keyframe_interval = 5;           // a key frame at least every this many frames (paper)
  int keyframe_min_matches = 500;      // or when fewer points match the last key frame (paper)
  int keyframe_min_interval = 3;       // but the second rule never sooner than this many
                                       // frames after the last key frame: on a scene where
                                       // few points match, key frames at every frame make the
                                       // map span a second and its error walk [frames]
  int restart_on_loss = 1;             // 1: a loss restarts the map at the predicted pose, so the
                                       // trajectory goes on (the robot); 0: the map is kept as it
                                       // was, to track on from a pose found otherwise (a body)
  std::string Check() const;
};

struct OdometryTimings {
  double match_ms = 0, pnp_ms = 0, pose_ms = 0, keyframe_ms = 0;
};

struct TrackResult {
  Pose3 ref_from_cam = Pose3::Identity();  // camera pose in the body's reference frame
  bool keyframe = false;
  bool initialised = false;  // this frame (re)started the map
  bool lost = false;         // tracking failed here; the pose is the motion prediction
  std::string loss_reason;   // why, when lost
  int visible_points = 0;    // local map points predicted inside the image
  int matches = 0;           // matched by projection
  int pnp_inliers = 0;
  int inliers = 0;  // kept by motion-only bundle adjustment
  int matched_last_keyframe = 0;
  std::vector<int> inlier_features;  // frame feature indices used for the pose
  OdometryTimings timings;
};

class StereoOdometry {
 public:
  StereoOdometry(const StereoRig& rig, const OdometryOptions& options);
  // Tracks one frame. usable_feature (optional, one flag per frame feature) limits tracking
  // to the features of this rigid body. The first frame defines the reference frame.
  // start_ref_from_cam (optional) replaces the motion prediction: where the body was found
  // again after a loss (options.restart_on_loss 0); the motion model starts again from rest,
  // and where the map does not match there, it starts again at that pose (`initialised`).
  // prior (optional): a motion model's expectation of this frame's pose, given from outside;
  // it replaces the constant-velocity prediction and is one more term of the pose's (and a key
  // frame's local) bundle adjustment.
  TrackResult Track(const StereoFrame& frame, const std::vector<uint8_t>* usable_feature = nullptr,
                    const Pose3* start_ref_from_cam = nullptr, const PosePrior* prior = nullptr);
  const LocalMap& map() const { return map_; }
  // The constant-velocity prediction of the next frame's ref_from_cam (the identity before the
  // first frame).
  Pose3 PredictedRefFromCam() const { return last_ref_from_cam_ * previous_cam_from_cam_; }

 private:
  struct Matches {
    std::vector<int> point_ids;  // per match: map point
    std::vector<int> features;   // per match: frame feature
  };
  Matches MatchLocalMap(const StereoFrame& frame, const Pose3& cam_from_ref,
                        const std::vector<uint8_t>& usable, int* visible);
  // cam_from_ref from PnP or predicted_cam_from_ref, whichever explains more matches.
  Pose3 RobustStart(const Matches& matches, const StereoFrame& frame,
                    const Pose3& predicted_cam_from_ref, int* pnp_inliers) const;
  // Motion-only BA from *cam_from_ref; returns the inliers and counts them into result.
  std::vector<TrackedFeature> RefinePose(const Matches& matches, const StereoFrame& frame,
                                         const PosePrior* prior, Pose3* cam_from_ref,
                                         TrackResult* result);
  // Key-frame decision (and local BA), then the motion model update.
  void Accept(const StereoFrame& frame, const Pose3& cam_from_ref,
              const std::vector<TrackedFeature>& tracked, const std::vector<uint8_t>& usable,
              const PosePrior* prior, TrackResult* result);
  void Restart(const StereoFrame& frame, const Pose3& ref_from_cam,
               const std::vector<uint8_t>& usable, TrackResult* result);

  StereoRig rig_;
  OdometryOptions options_;
  LocalMap map_;
  bool started_ = false;
  bool restarted_blind_ = false;  // the last restart found too few points to track against
  Pose3 last_ref_from_cam_ = Pose3::Identity();
  // The constant-velocity model: previous_cam_from_cam of the last frame step (maps a point
  // from the camera of the last frame tracked into the camera of the frame before it).
  Pose3 previous_cam_from_cam_ = Pose3::Identity();
  int frames_since_keyframe_ = 0;
};

}  // namespace mmvo
