// Every moving object's trajectory in the ground frame (the paper's section III-B): one
// ObjectTrack per object label, started when the label first shows, fed the label's features
// of each frame while the label lives, and turned into world_from_object by the robot's pose:
// world_from_object(t) = world_from_cam(t) * cam_from_ref(t) * ref_from_object, with
// ref_from_object the body frame of object_origin.h. Several trackers may run in one process.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "mmvo/conversion/object_track.h"
#include "mmvo/io/trajectory.h"

namespace mmvo {

struct ObjectTrackerOptions {
  ObjectTrackOptions track;
  std::string origin = "box_centre";  // the body frame written to objects/: box_centre or
                                      // surface_centroid (the paper's)
  std::string update = "offline";     // offline: every pose with the body frame from all the
                                      // points of the run; online: each pose with the one known
                                      // at its frame
  int max_live_objects = 32;  // at most this many live labels have an odometry at once; a label
                              // born beyond them is labelled but never tracked (dropped(): the
                              // cost and memory stay bounded with many movers) [labels]
  std::string Check() const;  // empty when valid
  OriginMethod Method() const { return ParseOriginMethod(origin); }
  bool Online() const { return update == "online"; }
};

class ObjectTracker {
 public:
  // Throws std::invalid_argument for invalid options.
  ObjectTracker(const StereoRig& rig, const ObjectTrackerOptions& options);
  // One frame: `labels` per feature (>0: an object, 0 static, -1 none); `live`: the object labels
  // still alive (a retired label's track stops); world_from_cam and floor_in_cam as in
  // ObjectTrack::Track.
  void Process(const StereoFrame& frame, const std::vector<int>& labels, const std::set<int>& live,
               const Pose3& world_from_cam, const std::optional<GroundPlane>& floor_in_cam);
  // world_from_object per object label with a pose, with the given body frame (the options'
  // is options.Method(), options.Online()).
  std::map<int, Trajectory> Trajectories(OriginMethod method, bool online) const;
  const std::map<int, std::unique_ptr<ObjectTrack>>& tracks() const { return tracks_; }
  // The labels given no odometry because max_live_objects were live when they were born, with
  // the frame index of that first frame.
  const std::map<int, int>& dropped() const { return dropped_; }

 private:
  StereoRig rig_;
  ObjectTrackerOptions options_;
  std::map<int, std::unique_ptr<ObjectTrack>> tracks_;
  std::map<int, int> dropped_;
};

}  // namespace mmvo
