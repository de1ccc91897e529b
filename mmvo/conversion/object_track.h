// The odometry of one moving object (one motion label): a StereoOdometry on the label's
// features tracks the camera against the body's reference frame (the camera where the body was
// first tracked), the points it keeps become the body's points in that frame, and
// object_origin.h turns them into the body frame. A frame with too few features of the label,
// or where tracking fails, is a gap: no pose is guessed. After a gap the body is found again
// by matching the frame's features to its points (relocalisation); when that keeps failing
// the track starts a new segment, with a reference frame of its own.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mmvo/conversion/face_centre.h"
#include "mmvo/conversion/face_heading.h"
#include "mmvo/conversion/object_origin.h"
#include "mmvo/io/trajectory.h"
#include "mmvo/odometry/stereo_odometry.h"

namespace mmvo {

// The robot's odometry options suit thousands of points; a body shows tens to hundreds.
OdometryOptions ObjectOdometryDefaults();

struct ObjectTrackOptions {
  OdometryOptions odometry = ObjectOdometryDefaults();
  int min_features = 10;  // a frame with fewer features of the label is a gap
  // A segment starts only on a frame where the median depth sigma of the label's stereo
  // features is at most this: a body's map begun far away blurs its box and tilts its odometry
  // for the whole segment (0.1 m: 4.1 m away on the paper's rig, 0.12 m baseline, 350 px, 0.25
  // px disparity sigma). Before, the label is tracked as a gap. 0: anywhere [m].
  double start_max_sigma_z_m = 0.1;
  int min_segment_poses = 10;  // offline, a segment with fewer poses is left out: its origin and
                               // axes rest on a few frames' points (online: all are kept)
  double gate_margin_m = 1.5;  // a feature of the label whose stereo point lies farther than this
                               // beyond the body's radius from its centre (DistanceBeyondBody:
                               // two depth sigmas along its ray allowed), where the odometry
                               // expects the body in the frame, is not the body's (another mover
                               // under its label) and is left out; 0: none [m]
  int min_landmark_found = 3;  // a map point is one of the body's points once it was a pose
                               // inlier in this many frames (the others may be mislabelled)
  int relocalise_max_distance = 50;  // descriptor match to the body's points [bits]
  double relocalise_ratio = 0.8;     // best distance below this share of the second best
  int relocalise_min_inliers = 6;    // PnP inliers that find the body again
  int relocalise_attempts = 10;      // failed frames with features before a new segment
  // With on_floor, a pose found again that tilts the body farther than on_floor_max_tilt_deg
  // from its segment's start is refused (a failed attempt): a far body's few points can match
  // its map tilted, and a body that did tip over in the gap starts a new segment, upright on
  // its own start.
  bool relocalise_upright = true;
  PnpOptions relocalise_pnp;  // the pose of the frame against the body's points
  OriginOptions origin;
  // The motion prior (off by default: see docs/objects.md): each frame's pose is expected where
  // the body's mean velocity in the ground frame over its last poses (its centre's shift and its
  // turn about it) would bring it, within these spreads per frame; none until that many frames
  // in a row have poses after a start or a gap. 0 and 0: no prior.
  double motion_prior_rotation_deg = 0;  // spread of the body's turn about the expected [deg]
  double motion_prior_position_m = 0;    // spread of its centre about the expected [m]
  int motion_prior_window = 10;          // the body's step is its mean over this many [frames]
  bool on_floor = true;  // bodies move on the floor (turn about up, slide along it): their poses
                         // drop the tilt and height changes the odometry estimated (floor_motion.h;
                         // needs the floor, i.e. the robot's start pose)
  double on_floor_max_tilt_deg = 15;    // but a segment whose estimate tilted farther than this
                                        // (90th percentile of its poses) is taken as not on the
                                        // floor (tumbling) and keeps six degrees of freedom [deg]
  double on_floor_max_sigma_z_m = 0.1;  // the tilt counts over the poses whose points' median
                                        // depth sigma is at most this (all where none is; 0:
                                        // all): a far body's odometry drifts in tilt [m]
  // While tracked, a body on the floor is expected upright at its segment's start tilt and
  // height, within these spreads per frame (a term of the pose's bundle adjustment): a far
  // body's few points leave its tilt, and through it its turn, weak. 0: no such prior.
  double on_floor_prior_tilt_deg = 0;     // spread of the tilt [deg]
  double on_floor_prior_height_m = 0.02;  // spread of its centre's height [m]
  // The heading of the faces (face_heading.h): each frame's tracked stereo points, in the ground
  // frame, give the box's heading up to a quarter turn; a smoother of its differences from the
  // odometry's turns the box_centre poses of segments on the floor onto it.
  bool face_heading = true;
  int face_heading_min_points = 25;         // a frame with fewer points gives no heading
  double face_heading_min_fit = 0.5;        // nor one whose points line a box's sides worse [0..1]
  double face_heading_min_sigma_deg = 0.3;  // a heading is never taken as surer than this [deg]
  double face_heading_drift_deg = 5;  // the odometry's turn drifts as a random walk of this much
                                      // per square root of a second [deg/sqrt(s)]
  double face_heading_jump_deg = 10;  // and may jump by this much where the pose jumped [deg]
  double face_heading_turn_accel_deg_s2 = 30;  // offline, a body's turn rate changes by about
                                               // this much per second (0: free) [deg/s^2]
  double face_heading_turn_accel_huber = 1;    // offline, a change beyond this many sigmas costs
                                               // linearly: bodies hold their turn rate and now
                                               // and then turn a corner (0: quadratic) [sigmas]
  double face_heading_step_huber = 3;  // offline, a step of the offset's walk beyond this many
                                       // sigmas costs linearly: the odometry's turn holds still
                                       // and jumps now and then (0: quadratic) [sigmas]
  double face_heading_huber = 3;       // online, a heading farther than this many sigmas from
                                       // the filter's prediction pulls it no harder [sigmas]
  double face_heading_cauchy = 2;      // offline, a heading r sigmas from the solution weighs
                                       // 1 / (1 + (r / this)^2): a stray pulls the less, the
                                       // farther it is (0: Huber at face_heading_huber) [sigmas]
  // Offline, the box_centre origin of each segment on the floor is fitted again to its points
  // as the turned poses place them (each by the frame that last refined it, among the frames
  // whose faces were measured), when those are at least this share of its points.
  bool face_heading_recentre = true;
  double face_heading_recentre_min_share = 0.5;  // [0..1]
  // Offline, each frame's stereo points, on the faces they show of the segment's box (its
  // output extents, the pose's heading), place the box's centre on the floor (face_centre.h);
  // a smoother of their differences from the odometry's centres moves the box_centre poses of
  // segments on the floor onto them: a far body's odometry drifts along the viewing ray.
  bool face_centre = true;
  double face_centre_drift_m = 0.05;         // the odometry's centre drifts off the true one by
                                             // this much per square root of a second [m/sqrt(s)]
  double face_centre_jump_m = 0.1;           // and may jump by this where its pose jumped [m]
  double face_centre_odometry_m = 0.03;      // the odometry's centre is good to this much, or to
  double face_centre_odometry_sigmas = 1;    // this many of its points' median depth sigma if
                                             // more: it drifts with its depth noise [m], [ratio]
  CentreMeasureOptions face_centre_measure;  // one frame's centre from its points
  double face_centre_huber = 3;              // a frame's centre farther than this many sigmas
                                             // from the smoother's pulls no harder [sigmas]
  // Offline, across a gap between segments on the floor, the body's axes continue by the
  // quarter turn that makes its turn over the gap that of its path: the direction it travelled
  // over its last poses before and its first poses after (a box is moved along one of its
  // axes: a carried or driven box turns with its path). Without it, or where the body did not
  // travel far enough on either side, by the quarter turn nearest to no turn.
  bool gap_turn_from_travel = true;
  double travel_window_s = 1.0;  // the poses a travel direction is taken over [s]
  double travel_min_m = 0.15;    // the least distance over them that gives a direction [m]
  // Offline, where a frame's faces are not seen, its body's path gives its heading (box_centre
  // poses of segments on the floor): the direction of travel over the travel window about the
  // pose, less the one angle the body kept to its path (up to a quarter turn) where its faces
  // were seen, enters the faces' smoother as a measurement.
  bool travel_heading = true;
  int travel_heading_min_frames = 30;         // frames with faces and travel that give the angle
  double travel_heading_max_spread_deg = 10;  // their RMS about it beyond which the body is not
                                              // taken as keeping one angle to its path [deg]
  double travel_heading_min_sigma_deg = 1;    // a path's direction is never surer than this [deg]
  std::string Check() const;                  // empty when valid
};

// How far a stereo point lies beyond a body's sphere (centre, radius; negative: inside), where
// its depth may be off by two sigmas along its ray: the point of that stretch nearest the
// centre counts (across the ray a stereo point is sure to a few millimetres) [m].
double DistanceBeyondBody(const Vec3& point_cam, double sigma_z_m, const Vec3& centre_cam,
                          double radius_m);

// One frame tracked: where the body's reference frame was, and the body frame each method
// gave from the points known then (the online origins).
struct ObjectPose {
  double time_s = 0;
  int segment = 0;
  Pose3 world_from_ref = Pose3::Identity();
  ObjectShape online[2];             // per OriginMethod (no points: none known yet)
  std::optional<FaceHeading> faces;  // the faces of the frame's tracked points (face_heading)
  std::vector<RayPoint> points;      // those points in the ground frame (face_centre)
  Vec3 camera_world = Vec3::Zero();  // the robot's camera centre of the frame
  double sigma_z_m = 0;              // the median depth sigma of the frame's points of the body [m]
  bool jumped = false;  // the odometry's turn may have jumped since the pose before: the second
                        // pose of a segment (the first against its map), or one found again
};

struct ObjectTrackStats {
  int first_frame = -1, last_frame = -1;
  int tracked = 0;          // frames with a pose
  int gaps = 0;             // frames of a live label without a pose
  int relocalisations = 0;  // found again after a gap
  int segments = 0;
  int gated_features = 0;  // features of the label left out as too far from the body
  double ms = 0;           // time spent on this body [ms]
};

class ObjectTrack {
 public:
  // Throws std::invalid_argument for invalid options.
  ObjectTrack(const StereoRig& rig, const ObjectTrackOptions& options);
  // One frame: `label_features` flags the label's features (one per frame feature); those too
  // far from the body are left out (gate_margin_m). world_from_cam: the robot's pose of the
  // frame; floor_in_cam: the floor in its camera, when known. Returns whether the frame got a
  // pose.
  bool Track(const StereoFrame& frame, const std::vector<uint8_t>& label_features,
             const Pose3& world_from_cam, const std::optional<GroundPlane>& floor_in_cam);
  // The body frame of a segment from all the points it gathered.
  ObjectShape FinalShape(int segment, OriginMethod method) const;
  // The box of a segment as the offline box_centre output placed it: the final shape, or its
  // refit on the turned poses (face_heading_recentre), with extents along the body's axes.
  ObjectShape OutputShape(int segment) const;
  // Whether the offline output leaves a segment out as too short (min_segment_poses).
  bool TooShort(int segment) const;
  // The newest segment the offline box_centre output keeps (-1: none).
  int LastOutputSegment() const;
  // world_from_object per pose: with each pose's online origin, or with its segment's final one;
  // poses without one (a segment that kept no points; online, before the first) are left out.
  // A segment's body axes continue the orientation of the pose before it. With on_floor, the
  // poses of the segments that moved on the floor are brought onto that motion.
  Trajectory Poses(OriginMethod method, bool online) const;
  // Per segment: whether its poses are taken as moving on the floor (on_floor, a floor known,
  // and the estimate's tilt within on_floor_max_tilt_deg).
  std::vector<bool> OnFloorSegments() const;
  const std::vector<ObjectPose>& poses() const { return poses_; }
  const ObjectTrackStats& stats() const { return stats_; }

 private:
  struct Landmark {
    Vec3 position_ref;
    Descriptor descriptor;
    int pose = -1;  // the poses_ entry of the frame that last refined it
  };
  struct Segment {
    std::unique_ptr<StereoOdometry> odometry;
    std::map<int, Landmark> landmarks;  // by map point id
    std::vector<Vec3> viewpoints_ref;   // camera centres of its key frames
    std::optional<GroundPlane> floor_ref;
    int first_pose = -1;    // index in poses_ of its first pose
    bool started = false;   // its first frame fixed its reference frame
    ObjectShape online[2];  // per OriginMethod, from the points of the last key frame
  };
  void StartSegment(const std::optional<GroundPlane>& floor_in_cam);
  // Whether the current segment has fewer poses than min_segment_poses.
  bool LastSegmentShort() const;
  // The camera pose against the segment's points, from the frame's features of the body.
  std::optional<Pose3> Relocalise(const StereoFrame& frame, const std::vector<uint8_t>& usable);
  // Clears the usable flags of the features too far from the body (gate_margin_m); returns
  // how many.
  int GateFarFeatures(const StereoFrame& frame, std::vector<uint8_t>* usable) const;
  // Whether the label's features are near enough to start a segment (start_max_sigma_z_m).
  bool NearEnoughToStart(const StereoFrame& frame, const std::vector<uint8_t>& usable) const;
  // Whether a pose found again (ref_from_cam) tilts the body farther than
  // on_floor_max_tilt_deg from its segment's start (with on_floor and a floor).
  bool TiltsOffTheFloor(const Pose3& ref_from_cam, const Pose3& world_from_cam) const;
  // The motion prior for this frame, when the last two frames were tracked.
  std::optional<PosePrior> MotionPrior(const StereoFrame& frame, const Pose3& world_from_cam,
                                       const std::optional<GroundPlane>& floor_in_cam) const;
  void Record(const StereoFrame& frame, const Pose3& ref_from_cam, const Pose3& world_from_cam,
              bool keyframe);
  std::vector<Vec3> Points(const Segment& segment) const;
  // The faces of the frame's tracked stereo points (none without a floor or enough points).
  // A segment's first frame has no pose inliers yet, only the label's points: of those, the
  // core (CorePoints) counts, so that a stray metres away neither turns the faces nor widens
  // their spread (which would make the heading look the surer). `sigma_z_m`: the median depth
  // sigma of the features' stereo points (MedianSigmaZ).
  std::optional<FaceHeading> Faces(const StereoFrame& frame, const std::vector<int>& features,
                                   double sigma_z_m, const Pose3& world_from_cam,
                                   const std::optional<GroundPlane>& floor_in_cam,
                                   bool first_frame) const;
  // The offsets of trajectory poses [first, end) (one segment) from their faces, about `up`;
  // with `crab`, also from the path of the poses whose faces were not seen (travel_heading).
  std::vector<OffsetSample> OffsetSamples(const Trajectory& trajectory,
                                          const std::vector<size_t>& pose_index, size_t first,
                                          size_t end, const Vec3& up,
                                          std::optional<double> crab) const;
  // The angle between the body's path and its faces' heading, up to a quarter turn, over the
  // poses on the floor that saw its faces while it travelled; none where they are fewer than
  // travel_heading_min_frames or spread wider than travel_heading_max_spread_deg (the body
  // does not keep one angle to its path) [rad].
  std::optional<double> TravelCrab(const Trajectory& trajectory,
                                   const std::vector<size_t>& pose_index,
                                   const std::vector<bool>& on_floor) const;
  // The floor's up (ground frame) of a segment with a floor.
  Vec3 SegmentUp(int segment) const;
  // Turns the box_centre poses of segments on the floor onto the faces' heading; `pose_index`
  // gives the poses_ entry of each trajectory pose.
  void TurnOntoFaces(Trajectory* trajectory, const std::vector<size_t>& pose_index,
                     const std::vector<bool>& on_floor, bool online) const;
  ObjectShape Shape(const Segment& segment, OriginMethod method) const;
  // Turns the poses of each segment after a gap, where the body stood upright around it, by the
  // quarter turns that make the
  // body's turn over the gap its path's (gap_turn_from_travel); later segments, whose axes
  // continued the turned ones, turn with them.
  void TurnWithTravel(Trajectory* trajectory, const std::vector<size_t>& pose_index,
                      const std::vector<bool>& on_floor) const;
  // True when the estimates of trajectory entries [from, to] (one segment's) tilt no farther
  // than on_floor_max_tilt_deg from the segment's start (and it has a floor).
  bool UprightOver(const std::vector<size_t>& pose_index, size_t from, size_t to) const;
  // Poses(), and with `recentred` the refit box of each segment (none where not refitted).
  Trajectory BuildPoses(OriginMethod method, bool online,
                        std::vector<std::optional<ObjectShape>>* recentred) const;
  // A segment's points in the body frame as the final pose (`trajectory`; `trajectory_of` gives
  // the entry of each poses_ entry, -1 for none) of the frame that last refined each places it,
  // among the frames whose faces were measured.
  std::vector<Vec3> PointsOnPoses(const Segment& segment, const Trajectory& trajectory,
                                  const std::vector<long>& trajectory_of) const;
  // Moves the box_centre origin of each segment on the floor to the centre of the box fitted to
  // its points as the final poses place them (face_heading_recentre); returns the refits (in
  // the body frame before the move).
  std::vector<std::optional<ObjectShape>> RecentreOnPoses(Trajectory* trajectory,
                                                          const std::vector<size_t>& pose_index,
                                                          const std::vector<bool>& on_floor) const;
  // Moves the box_centre poses of each segment on the floor onto the centres its frames' points
  // place (face_centre), with the segment's output box (`refits`, else its final shape).
  void MoveOntoFaceCentres(Trajectory* trajectory, const std::vector<size_t>& pose_index,
                           const std::vector<bool>& on_floor,
                           const std::vector<std::optional<ObjectShape>>& refits) const;
  // The frame's tracked stereo points in the ground frame, for face_centre.
  std::vector<RayPoint> RayPoints(const StereoFrame& frame, const std::vector<int>& features,
                                  const Pose3& world_from_cam) const;

  StereoRig rig_;
  ObjectTrackOptions options_;
  std::vector<Segment> segments_;
  bool anchored_ = false;  // the odometry's pose is the body's (no gap since)
  // The body's last poses in the ground frame, of consecutive frames of the segment, newest
  // last (at most motion_prior_window + 1), for the motion prior.
  std::deque<Pose3> recent_world_from_ref_;
  int last_frame_ = -1;  // frame index of the newest (-1: none)
  int failed_attempts_ = 0;
  std::vector<ObjectPose> poses_;
  ObjectTrackStats stats_;
};

}  // namespace mmvo
