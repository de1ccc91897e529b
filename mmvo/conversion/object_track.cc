#include "mmvo/conversion/object_track.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mmvo/conversion/floor_motion.h"
#include "mmvo/conversion/travel_heading.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/stopwatch.h"

namespace mmvo {
namespace {

// The turn of the body axes (right-multiplied) that brings world_R closest to previous_R: for a
// box, a quarter turn about its up axis (its symmetry: the fitted heading is known up to one);
// for the surface centroid, whose axes are arbitrary, any rotation.
Mat3 ContinuedAxes(OriginMethod method, const Mat3& world_R, const Mat3& previous_R) {
  if (method == OriginMethod::kSurfaceCentroid) return world_R.transpose() * previous_R;
  Mat3 best = Mat3::Identity();
  double best_angle = INFINITY;
  for (int quarter = 0; quarter < 4; ++quarter) {
    const Mat3 turn = AxisAngle(Vec3::UnitZ(), quarter * M_PI / 2);
    const double angle = RotationAngle(previous_R.transpose() * world_R * turn);
    if (angle < best_angle) best_angle = angle, best = turn;
  }
  return best;
}

// The end of the trajectory entries of the segment that entry `first` starts (`pose_index`
// gives the poses_ entry of each).
size_t SegmentEnd(const std::vector<ObjectPose>& poses, const std::vector<size_t>& pose_index,
                  size_t first) {
  size_t end = first;
  while (end < pose_index.size() &&
         poses[pose_index[end]].segment == poses[pose_index[first]].segment) {
    ++end;
  }
  return end;
}

// The centroid of an odometry's map points (zero for none).
Vec3 MapCentroid(const LocalMap& map) {
  Vec3 sum = Vec3::Zero();
  for (const auto& [id, point] : map.points()) sum += point.position_ref;
  return map.points().empty() ? sum : Vec3(sum / double(map.points().size()));
}

// The median depth sigma of the features' stereo points (infinity for none) [m].
double MedianSigmaZ(const StereoFrame& frame, const std::vector<int>& features) {
  std::vector<double> sigma;
  for (int f : features) {
    const FrameFeature& feature = frame.features[size_t(f)];
    if (feature.HasStereo()) sigma.push_back(feature.sigma_z_m);
  }
  return sigma.empty() ? std::numeric_limits<double>::infinity() : QuantileInPlace(sigma, 0.5);
}

std::vector<int> FlaggedIndices(const std::vector<uint8_t>& flags) {
  std::vector<int> indices;
  for (size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) indices.push_back(int(i));
  }
  return indices;
}

}  // namespace

double DistanceBeyondBody(const Vec3& point_cam, double sigma_z_m, const Vec3& centre_cam,
                          double radius_m) {
  const Vec3 ray = point_cam.normalized();
  const double slide = std::clamp((centre_cam - point_cam).dot(ray), -2 * sigma_z_m, 2 * sigma_z_m);
  return (point_cam + slide * ray - centre_cam).norm() - radius_m;
}

OdometryOptions ObjectOdometryDefaults() {
  OdometryOptions o;
  o.min_matches_narrow = 20;    // the wide search when even a body's few points are not found
  o.min_inliers = 8;            // a body far away shows ten or so stereo points
  o.keyframe_min_matches = 40;  // a key frame when its points thin out, not at every frame
  o.keyframe_min_interval = 1;  // and at once: a body's few points thin out within frames
  o.restart_on_loss = 0;        // the body's map stays, to track on from where its points
                                // find it again (no guessed pose after a gap)
  return o;
}

std::string ObjectTrackOptions::Check() const {
  if (std::string e = odometry.Check(); !e.empty()) return "odometry: " + e;
  if (std::string e = origin.Check(); !e.empty()) return "origin: " + e;
  if (std::string e = relocalise_pnp.Check(); !e.empty()) return "relocalise_pnp: " + e;
  if (min_features < odometry.min_inliers) return "min_features must be >= odometry.min_inliers";
  if (!(start_max_sigma_z_m >= 0)) return "start_max_sigma_z_m must be >= 0";
  if (min_segment_poses < 1) return "min_segment_poses must be >= 1";
  if (min_landmark_found < 1) return "min_landmark_found must be >= 1";
  if (relocalise_max_distance < 0 || relocalise_max_distance > 256) {
    return "relocalise_max_distance must be in [0, 256]";
  }
  if (!(relocalise_ratio > 0 && relocalise_ratio <= 1)) return "relocalise_ratio must be in (0, 1]";
  if (relocalise_min_inliers < 4) return "relocalise_min_inliers must be >= 4";
  if (relocalise_attempts < 1) return "relocalise_attempts must be >= 1";
  if (!(motion_prior_rotation_deg >= 0 && motion_prior_position_m >= 0) ||
      ((motion_prior_rotation_deg > 0) != (motion_prior_position_m > 0))) {
    return "motion_prior_rotation_deg and motion_prior_position_m must both be > 0, or both 0";
  }
  if (motion_prior_window < 1) return "motion_prior_window must be >= 1";
  if (!(on_floor_prior_tilt_deg >= 0)) return "on_floor_prior_tilt_deg must be >= 0";
  if (on_floor_prior_tilt_deg > 0 && !(on_floor_prior_height_m > 0)) {
    return "on_floor_prior_height_m must be > 0 where on_floor_prior_tilt_deg is";
  }
  if (face_heading_min_points < 3) return "face_heading_min_points must be >= 3";
  if (!(face_heading_min_fit >= 0 && face_heading_min_fit <= 1)) {
    return "face_heading_min_fit must be in [0, 1]";
  }
  if (!(face_heading_min_sigma_deg > 0)) return "face_heading_min_sigma_deg must be > 0";
  if (!(face_heading_drift_deg > 0)) return "face_heading_drift_deg must be > 0";
  if (!(face_heading_huber > 0)) return "face_heading_huber must be > 0";
  if (!(face_heading_cauchy >= 0)) return "face_heading_cauchy must be >= 0";
  if (!(face_heading_turn_accel_huber >= 0)) return "face_heading_turn_accel_huber must be >= 0";
  if (!(face_heading_step_huber >= 0)) return "face_heading_step_huber must be >= 0";
  if (!(face_heading_recentre_min_share >= 0 && face_heading_recentre_min_share <= 1)) {
    return "face_heading_recentre_min_share must be in [0, 1]";
  }
  if (!(face_heading_jump_deg >= 0)) return "face_heading_jump_deg must be >= 0";
  if (!(face_centre_odometry_m > 0 && face_centre_odometry_sigmas >= 0)) {
    return "face_centre_odometry_m must be > 0 and face_centre_odometry_sigmas >= 0";
  }
  if (!(face_centre_drift_m > 0 && face_centre_jump_m >= 0 && face_centre_huber > 0)) {
    return "face_centre_drift_m and face_centre_huber must be > 0, face_centre_jump_m >= 0";
  }
  if (face_centre_measure.min_points < 3 || !(face_centre_measure.surface_sigma_m > 0) ||
      !(face_centre_measure.huber_sigmas > 0)) {
    return "face_centre_measure: min_points must be >= 3, surface_sigma_m and huber_sigmas > 0";
  }
  if (!(face_heading_turn_accel_deg_s2 >= 0)) return "face_heading_turn_accel_deg_s2 must be >= 0";
  if (!(gate_margin_m >= 0)) return "gate_margin_m must be >= 0";
  if (!(travel_window_s > 0 && travel_min_m > 0)) {
    return "travel_window_s and travel_min_m must be > 0";
  }
  if (travel_heading_min_frames < 1) return "travel_heading_min_frames must be >= 1";
  if (!(travel_heading_max_spread_deg >= 0)) return "travel_heading_max_spread_deg must be >= 0";
  if (!(travel_heading_min_sigma_deg > 0)) return "travel_heading_min_sigma_deg must be > 0";
  if (!(on_floor_max_sigma_z_m >= 0)) return "on_floor_max_sigma_z_m must be >= 0";
  if (!(on_floor_max_tilt_deg >= 0 && on_floor_max_tilt_deg <= 180)) {
    return "on_floor_max_tilt_deg must be in [0, 180]";
  }
  return "";
}

ObjectTrack::ObjectTrack(const StereoRig& rig, const ObjectTrackOptions& options)
    : rig_(rig), options_(options) {
  CheckOptions(options, "object track options");
}

void ObjectTrack::StartSegment(const std::optional<GroundPlane>& floor_in_cam) {
  Segment segment;
  segment.odometry = std::make_unique<StereoOdometry>(rig_, options_.odometry);
  segment.floor_ref = floor_in_cam;  // the reference frame is this frame's camera
  segments_.push_back(std::move(segment));
  ++stats_.segments;
  failed_attempts_ = 0;
}

std::optional<Pose3> ObjectTrack::Relocalise(const StereoFrame& frame,
                                             const std::vector<uint8_t>& usable) {
  const Segment& segment = segments_.back();
  std::vector<PoseObservation> observations;
  for (size_t f = 0; f < frame.features.size(); ++f) {
    if (!usable[f]) continue;
    int best = 257, second = 257;
    const Landmark* match = nullptr;
    for (const auto& [id, landmark] : segment.landmarks) {
      const int d = HammingDistance(frame.features[f].descriptor, landmark.descriptor);
      if (d < best) {
        second = best, best = d, match = &landmark;
      } else if (d < second) {
        second = d;
      }
    }
    if (!match || best > options_.relocalise_max_distance) continue;
    if (second <= 256 && best >= options_.relocalise_ratio * second) continue;
    observations.push_back(
        {match->position_ref, {frame.features[f].pixel, frame.features[f].u_right}});
  }
  if (int(observations.size()) < options_.relocalise_min_inliers) return std::nullopt;
  std::vector<Vec3> points;
  std::vector<Vec2> pixels;
  for (const PoseObservation& o : observations) {
    points.push_back(o.point_ref);
    pixels.push_back(o.measurement.pixel);
  }
  const PnpResult pnp = SolvePnpUsac(points, pixels, rig_.left, options_.relocalise_pnp);
  if (!pnp.ok || int(pnp.inliers.size()) < options_.relocalise_min_inliers) return std::nullopt;
  // The stereo depth of the matches refines the pose that PnP found from pixels alone.
  Pose3 cam_from_ref = pnp.cam_from_ref;
  const std::vector<bool> inlier =
      OptimizePose(rig_, observations, options_.odometry.adjustment, &cam_from_ref);
  if (std::count(inlier.begin(), inlier.end(), true) < options_.relocalise_min_inliers) {
    return std::nullopt;
  }
  return cam_from_ref.inverse();
}

bool ObjectTrack::TiltsOffTheFloor(const Pose3& ref_from_cam, const Pose3& world_from_cam) const {
  const Segment& segment = segments_.back();
  if (!options_.on_floor || !segment.floor_ref || segment.first_pose < 0) return false;
  const Pose3& start = poses_[size_t(segment.first_pose)].world_from_ref;
  const double tilt = TiltChange(world_from_cam * ref_from_cam.inverse(), start,
                                 start.linear() * segment.floor_ref->up);
  return !(tilt <= options_.on_floor_max_tilt_deg * M_PI / 180);
}

std::optional<PosePrior> ObjectTrack::MotionPrior(
    const StereoFrame& frame, const Pose3& world_from_cam,
    const std::optional<GroundPlane>& floor_in_cam) const {
  const int window = options_.motion_prior_window;
  if (!anchored_ || segments_.empty()) return std::nullopt;
  const Segment& segment = segments_.back();
  const bool motion = options_.motion_prior_rotation_deg > 0 && last_frame_ == frame.index - 1 &&
                      int(recent_world_from_ref_.size()) >= window + 1;
  const bool floor = options_.on_floor && options_.on_floor_prior_tilt_deg > 0 && floor_in_cam &&
                     segment.floor_ref && segment.first_pose >= 0;
  if (!motion && !floor) return std::nullopt;
  PosePrior prior;
  const ObjectShape& box = segment.online[int(OriginMethod::kBoxCentre)];
  if (box.points > 0) {
    prior.pivot_ref = box.ref_from_object.translation();
  } else {
    prior.pivot_ref = MapCentroid(segment.odometry->map());
  }
  Pose3 world_from_ref_next = world_from_cam * segment.odometry->PredictedRefFromCam().inverse();
  if (motion) {
    // Constant velocity in the ground frame over the window: the mean turn per frame, about the
    // pivot (the body's centre; a turn about the reference frame, which may stand metres off
    // the body, would swing it wide), and the mean shift of the pivot per frame.
    const Pose3& first = recent_world_from_ref_.front();
    const Pose3& last = recent_world_from_ref_.back();
    const Eigen::AngleAxisd turn(Mat3(last.linear() * first.linear().transpose()));
    const Mat3 step_turn = AxisAngle(turn.axis(), turn.angle() / window);
    const Vec3& c = prior.pivot_ref;
    const Vec3 centre_next = last * c + (last * c - first * c) / window;
    const Mat3 rotation_next = step_turn * last.linear();
    world_from_ref_next = MakePose(rotation_next, centre_next - rotation_next * c);
    prior.rotation_sigma_rad = options_.motion_prior_rotation_deg * M_PI / 180;
    prior.position_sigma_m = options_.motion_prior_position_m;
  }
  if (floor) {
    // Upright at the segment's start tilt and height; the turn and the slide stay the
    // odometry's (or the motion model's).
    const Pose3& start = poses_[size_t(segment.first_pose)].world_from_ref;
    world_from_ref_next = OnFloor(world_from_ref_next, start, SegmentUp(int(segments_.size()) - 1));
    prior.up_cam = floor_in_cam->up;
    prior.tilt_sigma_rad = options_.on_floor_prior_tilt_deg * M_PI / 180;
    prior.height_sigma_m = options_.on_floor_prior_height_m;
  }
  prior.cam_from_ref = world_from_cam.inverse() * world_from_ref_next;
  return prior;
}

int ObjectTrack::GateFarFeatures(const StereoFrame& frame, std::vector<uint8_t>* usable) const {
  if (options_.gate_margin_m <= 0 || !anchored_ || segments_.empty() || !segments_.back().started) {
    return 0;
  }
  const StereoOdometry& odometry = *segments_.back().odometry;
  const auto& points = odometry.map().points();
  if (points.size() < 3) return 0;
  // The body's centre and radius from its map (the 90th percentile: a few mislabelled points
  // do not widen it), placed in this frame by the odometry's prediction (not by the label's
  // features: another mover may bring as many as the body).
  const Vec3 centre_ref = MapCentroid(odometry.map());
  std::vector<double> distance;
  for (const auto& [id, point] : points)
    distance.push_back((point.position_ref - centre_ref).norm());
  const double radius = QuantileInPlace(distance, 0.9);
  const Vec3 centre_cam = odometry.PredictedRefFromCam().inverse() * centre_ref;
  int gated = 0;
  for (size_t f = 0; f < frame.features.size(); ++f) {
    const FrameFeature& feature = frame.features[f];
    if (!(*usable)[f] || !feature.HasStereo()) continue;
    if (DistanceBeyondBody(feature.point_cam, feature.sigma_z_m, centre_cam, radius) >
        options_.gate_margin_m) {
      (*usable)[f] = 0, ++gated;
    }
  }
  return gated;
}

bool ObjectTrack::NearEnoughToStart(const StereoFrame& frame,
                                    const std::vector<uint8_t>& usable) const {
  if (options_.start_max_sigma_z_m <= 0) return true;
  return MedianSigmaZ(frame, FlaggedIndices(usable)) <= options_.start_max_sigma_z_m;
}

std::vector<Vec3> ObjectTrack::Points(const Segment& segment) const {
  std::vector<Vec3> points;
  points.reserve(segment.landmarks.size());
  for (const auto& [id, landmark] : segment.landmarks) points.push_back(landmark.position_ref);
  return points;
}

ObjectShape ObjectTrack::Shape(const Segment& segment, OriginMethod method) const {
  const std::vector<Vec3> points = Points(segment);
  if (points.empty()) return {};
  return EstimateOrigin(method, points, segment.viewpoints_ref, segment.floor_ref, options_.origin);
}

void ObjectTrack::Record(const StereoFrame& frame, const Pose3& ref_from_cam,
                         const Pose3& world_from_cam, bool keyframe) {
  Segment& segment = segments_.back();
  // The map's points as refined so far; a point culled from the map keeps its last position.
  for (const auto& [id, point] : segment.odometry->map().points()) {
    if (point.found >= options_.min_landmark_found) {
      segment.landmarks[id] = {point.position_ref, point.descriptor, int(poses_.size())};
    }
  }
  if (keyframe) {
    segment.viewpoints_ref.push_back(ref_from_cam.translation());
    for (OriginMethod m : {OriginMethod::kBoxCentre, OriginMethod::kSurfaceCentroid}) {
      const ObjectShape shape = Shape(segment, m);
      if (shape.points > 0) segment.online[int(m)] = shape;
    }
  }
  ObjectPose pose;
  pose.time_s = frame.time_s;
  pose.segment = int(segments_.size()) - 1;
  pose.world_from_ref = world_from_cam * ref_from_cam.inverse();
  pose.camera_world = world_from_cam.translation();
  if (last_frame_ != frame.index - 1 || poses_.empty() || poses_.back().segment != pose.segment) {
    recent_world_from_ref_.clear();
  }
  recent_world_from_ref_.push_back(pose.world_from_ref);
  if (int(recent_world_from_ref_.size()) > options_.motion_prior_window + 1) {
    recent_world_from_ref_.pop_front();
  }
  last_frame_ = frame.index;
  for (int m = 0; m < 2; ++m) pose.online[m] = segment.online[m];
  if (segment.first_pose < 0) segment.first_pose = int(poses_.size());
  poses_.push_back(pose);
  if (stats_.first_frame < 0) stats_.first_frame = frame.index;
  stats_.last_frame = frame.index;
  ++stats_.tracked;
}

bool ObjectTrack::Track(const StereoFrame& frame, const std::vector<uint8_t>& label_features,
                        const Pose3& world_from_cam,
                        const std::optional<GroundPlane>& floor_in_cam) {
  if (label_features.size() != frame.features.size()) {
    throw std::invalid_argument("ObjectTrack::Track: one usable flag per feature expected");
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<uint8_t> usable = label_features;
  stats_.gated_features += GateFarFeatures(frame, &usable);
  const bool tracked = [&] {
    int count = 0;
    for (uint8_t u : usable) count += u;
    if (count < options_.min_features) {
      anchored_ = false;
      return false;
    }
    // A segment too short to be kept offline is too short to be found again by: its map rests
    // on a few frames' points.
    if (segments_.empty() ||
        (!anchored_ && (failed_attempts_ >= options_.relocalise_attempts || LastSegmentShort()))) {
      if (!NearEnoughToStart(frame, usable)) {
        anchored_ = false;
        return false;
      }
      StartSegment(floor_in_cam);
    }
    StereoOdometry& odometry = *segments_.back().odometry;
    if (!segments_.back().started) {
      // A new segment: this frame's camera is its reference frame.
      const TrackResult r = odometry.Track(frame, &usable);
      segments_.back().started = true;
      anchored_ = true;
      Record(frame, r.ref_from_cam, world_from_cam, true);
      // The map starts from all of the frame's stereo points of the body.
      const std::vector<int> started_from = FlaggedIndices(usable);
      poses_.back().sigma_z_m = MedianSigmaZ(frame, started_from);
      poses_.back().faces =
          Faces(frame, started_from, poses_.back().sigma_z_m, world_from_cam, floor_in_cam, true);
      poses_.back().points = RayPoints(frame, started_from, world_from_cam);
      return true;
    }
    std::optional<Pose3> found_at;
    if (!anchored_) {
      // Found again by its points, then tracked on against the map it had (or a map started
      // there, where that one does not match).
      found_at = Relocalise(frame, usable);
      if (!found_at ||
          (options_.relocalise_upright && TiltsOffTheFloor(*found_at, world_from_cam))) {
        ++failed_attempts_;
        return false;
      }
    }
    const std::optional<PosePrior> prior =
        found_at ? std::nullopt : MotionPrior(frame, world_from_cam, floor_in_cam);
    const TrackResult r =
        odometry.Track(frame, &usable, found_at ? &*found_at : nullptr, prior ? &*prior : nullptr);
    if (r.lost || (r.initialised && !found_at)) {
      // The odometry could not tell this pose: a gap, found again by the body's points; with
      // none to find it by, the next frame starts a new segment.
      anchored_ = false;
      if (segments_.back().landmarks.empty()) failed_attempts_ = options_.relocalise_attempts;
      return false;
    }
    if (found_at) {
      ++stats_.relocalisations;
      failed_attempts_ = 0;
    }
    anchored_ = true;
    Record(frame, r.ref_from_cam, world_from_cam, r.keyframe);
    poses_.back().sigma_z_m = MedianSigmaZ(frame, r.inlier_features);
    poses_.back().faces = Faces(frame, r.inlier_features, poses_.back().sigma_z_m, world_from_cam,
                                floor_in_cam, false);
    poses_.back().points = RayPoints(frame, r.inlier_features, world_from_cam);
    // The second pose of a segment is the first against its map, whose turn may be off by what
    // the first frame's points leave open; a pose found again, by what the match leaves open.
    poses_.back().jumped = found_at || poses_.size() == size_t(segments_.back().first_pose) + 2;
    return true;
  }();
  if (!tracked && !segments_.empty()) ++stats_.gaps;
  stats_.ms += MsSince(start);
  return tracked;
}

std::optional<FaceHeading> ObjectTrack::Faces(const StereoFrame& frame,
                                              const std::vector<int>& features, double sigma_z_m,
                                              const Pose3& world_from_cam,
                                              const std::optional<GroundPlane>& floor_in_cam,
                                              bool first_frame) const {
  if (!options_.face_heading || !floor_in_cam) return std::nullopt;
  std::vector<Vec3> points_world;
  for (int i : features) {
    const FrameFeature& feature = frame.features[size_t(i)];
    if (feature.HasStereo()) points_world.push_back(world_from_cam * feature.point_cam);
  }
  if (points_world.empty()) return std::nullopt;
  const Vec3 up = world_from_cam.linear() * floor_in_cam->up.normalized();
  if (first_frame) points_world = CorePoints(points_world, up, options_.origin);
  return MeasureFaceHeading(points_world, sigma_z_m, up, options_.origin,
                            options_.face_heading_min_points, options_.face_heading_min_fit);
}

std::vector<RayPoint> ObjectTrack::RayPoints(const StereoFrame& frame,
                                             const std::vector<int>& features,
                                             const Pose3& world_from_cam) const {
  std::vector<RayPoint> points;
  if (!options_.face_centre) return points;
  for (int i : features) {
    const FrameFeature& feature = frame.features[size_t(i)];
    if (feature.HasStereo())
      points.push_back({world_from_cam * feature.point_cam, feature.sigma_z_m});
  }
  return points;
}

std::vector<OffsetSample> ObjectTrack::OffsetSamples(const Trajectory& trajectory,
                                                     const std::vector<size_t>& pose_index,
                                                     size_t first, size_t end, const Vec3& up,
                                                     std::optional<double> crab) const {
  const double min_sigma = options_.face_heading_min_sigma_deg * M_PI / 180;
  const double min_travel_sigma = options_.travel_heading_min_sigma_deg * M_PI / 180;
  std::vector<OffsetSample> samples;
  QuarterContinuation quarters;  // the offsets continued past quarter turns
  for (size_t i = first; i < end; ++i) {
    const Pose3& pose = trajectory[i].pose;
    const ObjectPose& tracked = poses_[pose_index[i]];
    OffsetSample sample{trajectory[i].time_s, std::nullopt, 0, tracked.jumped};
    // The turn about up of the pose's x axis, unwrapped along the segment.
    const double yaw = YawAbout(pose, up);
    sample.odometry_yaw_rad =
        samples.empty() ? yaw
                        : samples.back().odometry_yaw_rad +
                              std::remainder(yaw - samples.back().odometry_yaw_rad, 2 * M_PI);
    if (tracked.faces) {
      sample.offset_rad = HeadingOffset(pose.linear(), *tracked.faces, up);
      sample.sigma_rad = std::max(tracked.faces->sigma_rad, min_sigma);
    } else if (crab) {
      const std::optional<TravelOffset> travel =
          OffsetFromTravel(trajectory, first, end, i, up, *crab, options_.travel_window_s,
                           options_.travel_min_m, min_travel_sigma);
      if (travel) sample.offset_rad = travel->offset_rad, sample.sigma_rad = travel->sigma_rad;
    }
    if (sample.offset_rad) {
      // Continued from the recent offsets: the odometry may drift past an eighth of a turn.
      sample.offset_rad = quarters.Continue(*sample.offset_rad);
    }
    samples.push_back(sample);
  }
  return samples;
}

std::optional<double> ObjectTrack::TravelCrab(const Trajectory& trajectory,
                                              const std::vector<size_t>& pose_index,
                                              const std::vector<bool>& on_floor) const {
  if (!options_.travel_heading) return std::nullopt;
  // Over every pose on the floor whose faces were seen while it travelled: the angle between
  // its path and its faces.
  std::vector<double> crabs;
  for (size_t first = 0, end = 0; first < pose_index.size(); first = end) {
    const int segment = poses_[pose_index[first]].segment;
    end = SegmentEnd(poses_, pose_index, first);
    if (!on_floor[size_t(segment)]) continue;
    const Vec3 up = SegmentUp(segment);
    for (size_t i = first; i < end; ++i) {
      const std::optional<FaceHeading>& faces = poses_[pose_index[i]].faces;
      if (!faces) continue;
      const auto [from, to] = TravelWindow(trajectory, first, end, i, options_.travel_window_s);
      const std::optional<Travel> travel =
          MeasureTravel(trajectory, from, to, up, options_.travel_min_m);
      if (!travel) continue;
      crabs.push_back(travel->against_heading_rad -
                      HeadingOffset(trajectory[i].pose.linear(), *faces, up));
    }
  }
  if (int(crabs.size()) < options_.travel_heading_min_frames) return std::nullopt;
  const QuarterMean crab = MeanUpToQuarter(crabs);
  if (crab.spread_rad > options_.travel_heading_max_spread_deg * M_PI / 180) return std::nullopt;
  return crab.angle_rad;
}

Vec3 ObjectTrack::SegmentUp(int segment) const {
  const Segment& s = segments_[size_t(segment)];
  return (poses_[size_t(s.first_pose)].world_from_ref.linear() * s.floor_ref->up).normalized();
}

void ObjectTrack::TurnOntoFaces(Trajectory* trajectory, const std::vector<size_t>& pose_index,
                                const std::vector<bool>& on_floor, bool online) const {
  OffsetModel model;
  model.drift_rad_per_sqrt_s = options_.face_heading_drift_deg * M_PI / 180;
  model.jump_rad = options_.face_heading_jump_deg * M_PI / 180;
  model.huber_sigmas = options_.face_heading_huber;
  model.cauchy_sigmas = options_.face_heading_cauchy;
  model.step_huber_sigmas = options_.face_heading_step_huber;
  model.turn_accel_rad_s2 = options_.face_heading_turn_accel_deg_s2 * M_PI / 180;
  model.turn_accel_huber_sigmas = options_.face_heading_turn_accel_huber;
  // Offline, the path gives the heading where the faces are not seen (travel_heading).
  const std::optional<double> crab =
      online ? std::nullopt : TravelCrab(*trajectory, pose_index, on_floor);
  // One segment at a time: each has body axes of its own.
  for (size_t first = 0, end = 0; first < pose_index.size(); first = end) {
    const int segment = poses_[pose_index[first]].segment;
    end = SegmentEnd(poses_, pose_index, first);
    if (!on_floor[size_t(segment)]) continue;
    const Vec3 up = SegmentUp(segment);
    const std::vector<std::optional<double>> turns =
        SmoothOffsets(OffsetSamples(*trajectory, pose_index, first, end, up, crab), model, online);
    for (size_t i = first; i < end; ++i) {
      if (!turns[i - first]) continue;
      // About the frame's points where it has them: those were seen where they are, and the
      // body turned about them; else about the body's origin.
      Pose3& pose = (*trajectory)[i].pose;
      const std::optional<FaceHeading>& faces = poses_[pose_index[i]].faces;
      pose = TurnAbout(pose, up, *turns[i - first],
                       faces ? faces->centroid_world : Vec3(pose.translation()));
    }
  }
}

void ObjectTrack::TurnWithTravel(Trajectory* trajectory, const std::vector<size_t>& pose_index,
                                 const std::vector<bool>& on_floor) const {
  const double window = options_.travel_window_s;
  int quarters = 0;  // the turn of the segments so far, which later ones continued
  for (size_t first = 0, end = 0; first < pose_index.size(); first = end) {
    const int segment = poses_[pose_index[first]].segment;
    end = SegmentEnd(poses_, pose_index, first);
    if (first == 0) continue;
    const int before_segment = poses_[pose_index[first - 1]].segment;
    Trajectory& t = *trajectory;
    // The last poses before the gap (back to the segment's start) and the first after it.
    size_t before = first - 1;
    while (before > 0 && poses_[pose_index[before - 1]].segment == before_segment &&
           t[first - 1].time_s - t[before - 1].time_s <= window) {
      --before;
    }
    size_t after = first;
    while (after + 1 < end && t[after + 1].time_s - t[first].time_s <= window) ++after;
    // Upright on the floor around the gap: over the whole segment, or over the travel window
    // (a segment may tilt later, e.g. found again on a few far points, and still show its
    // path at the gap).
    const bool upright_after = on_floor[size_t(segment)] || UprightOver(pose_index, first, after);
    const bool upright_before =
        on_floor[size_t(before_segment)] || UprightOver(pose_index, before, first - 1);
    if (!upright_after || !upright_before) {
      quarters = 0;  // a body off the floor continued its axes freely
      continue;
    }
    const Vec3 up = SegmentUp(segment);
    // How the body moved against its heading over each window (a box carried or driven along
    // one of its axes keeps this up to quarter turns while its path turns).
    const std::optional<Travel> travel_before =
        MeasureTravel(t, before, first - 1, up, options_.travel_min_m);
    const std::optional<Travel> travel_after =
        MeasureTravel(t, first, after, up, options_.travel_min_m);
    int turn = 0;
    if (travel_before && travel_after) {
      // The quarter turns of the axes after the gap (those of the segments before included)
      // that keep the body's path along the same body axis.
      turn =
          int(std::lround(std::remainder(travel_after->against_heading_rad - quarters * M_PI / 2 -
                                             travel_before->against_heading_rad,
                                         2 * M_PI) /
                          (M_PI / 2)));
    }
    quarters += turn;
    if (quarters % 4 == 0) continue;
    // The body axes turn about the body's up (its origin stays): right-multiplied.
    for (size_t i = first; i < end; ++i) {
      Pose3& pose = t[i].pose;
      const Vec3 up_body = pose.linear().transpose() * up;
      pose.linear() = pose.linear() * AxisAngle(up_body, quarters * M_PI / 2);
    }
  }
}

bool ObjectTrack::UprightOver(const std::vector<size_t>& pose_index, size_t from, size_t to) const {
  const Segment& segment = segments_[size_t(poses_[pose_index[from]].segment)];
  if (!options_.on_floor || !segment.floor_ref || segment.first_pose < 0) return false;
  const Pose3& start = poses_[size_t(segment.first_pose)].world_from_ref;
  const Vec3 up = start.linear() * segment.floor_ref->up;
  for (size_t k = from; k <= to; ++k) {
    const double tilt = TiltChange(poses_[pose_index[k]].world_from_ref, start, up);
    if (!(tilt <= options_.on_floor_max_tilt_deg * M_PI / 180)) return false;
  }
  return true;
}

std::vector<Vec3> ObjectTrack::PointsOnPoses(const Segment& segment, const Trajectory& trajectory,
                                             const std::vector<long>& trajectory_of) const {
  // The map was built along the odometry, whose turn drifted, and the poses were turned onto
  // the faces since. Only frames whose faces were measured: elsewhere the turn is the
  // smoother's guess.
  std::vector<Vec3> points_object;
  for (const auto& [id, landmark] : segment.landmarks) {
    const long j = landmark.pose >= 0 ? trajectory_of[size_t(landmark.pose)] : -1;
    if (j < 0 || !poses_[size_t(landmark.pose)].faces) continue;
    points_object.push_back(trajectory[size_t(j)].pose.inverse() *
                            poses_[size_t(landmark.pose)].world_from_ref * landmark.position_ref);
  }
  return points_object;
}

std::vector<std::optional<ObjectShape>> ObjectTrack::RecentreOnPoses(
    Trajectory* trajectory, const std::vector<size_t>& pose_index,
    const std::vector<bool>& on_floor) const {
  std::vector<std::optional<ObjectShape>> refits(segments_.size());
  std::vector<long> trajectory_of(poses_.size(), -1);  // per poses_ entry
  for (size_t j = 0; j < pose_index.size(); ++j) trajectory_of[pose_index[j]] = long(j);
  for (size_t s = 0; s < segments_.size(); ++s) {
    const Segment& segment = segments_[s];
    if (!on_floor[s] || segment.landmarks.empty() || segment.first_pose < 0) continue;
    const long first = trajectory_of[size_t(segment.first_pose)];
    if (first < 0) continue;
    const std::vector<Vec3> points_object = PointsOnPoses(segment, *trajectory, trajectory_of);
    if (double(points_object.size()) <
        options_.face_heading_recentre_min_share * double(segment.landmarks.size())) {
      continue;  // the refit would describe another part of the body than the map
    }
    // The floor and the cameras in the body frame, by the segment's first pose.
    const Pose3 object_from_ref = (*trajectory)[size_t(first)].pose.inverse() *
                                  poses_[size_t(segment.first_pose)].world_from_ref;
    std::vector<Vec3> viewpoints_object;
    for (const Vec3& v : segment.viewpoints_ref) viewpoints_object.push_back(object_from_ref * v);
    ObjectShape refit = BoxCentre(points_object, viewpoints_object,
                                  segment.floor_ref->In(object_from_ref), options_.origin);
    const Vec3 shift = refit.ref_from_object.translation();
    for (size_t j = 0; j < trajectory->size(); ++j) {
      if (poses_[pose_index[j]].segment != int(s)) continue;
      Pose3& pose = (*trajectory)[j].pose;
      pose.translation() += pose.linear() * shift;
    }
    // Its extents along the body's axes (the refit's heading may be a quarter turn from them).
    const Vec3 refit_x = refit.ref_from_object.linear().col(0);
    if (std::abs(refit_x.y()) > std::abs(refit_x.x())) {
      std::swap(refit.extent_m.x(), refit.extent_m.y());
      std::swap(refit.seen_x, refit.seen_y);
    }
    refits[s] = refit;
  }
  return refits;
}

void ObjectTrack::MoveOntoFaceCentres(Trajectory* trajectory, const std::vector<size_t>& pose_index,
                                      const std::vector<bool>& on_floor,
                                      const std::vector<std::optional<ObjectShape>>& refits) const {
  CentreModel model;
  model.drift_m_per_sqrt_s = options_.face_centre_drift_m;
  model.jump_m = options_.face_centre_jump_m;
  model.huber_sigmas = options_.face_centre_huber;
  for (size_t first = 0, end = 0; first < pose_index.size(); first = end) {
    const int segment = poses_[pose_index[first]].segment;
    end = SegmentEnd(poses_, pose_index, first);
    if (!on_floor[size_t(segment)]) continue;
    const ObjectShape shape = refits[size_t(segment)]
                                  ? *refits[size_t(segment)]
                                  : FinalShape(segment, OriginMethod::kBoxCentre);
    const Vec3 up = SegmentUp(segment);
    const auto [e1, e2] = FloorBasis(up);
    // The shape's x axis in the ground frame at the segment's first pose: the output's body
    // axes may be a quarter turn from it (continued axes), and the extents go with the shape's.
    const ObjectPose& start = poses_[pose_index[first]];
    const Vec3 shape_x = (start.world_from_ref * shape.ref_from_object).linear().col(0);
    const Vec3 pose_x = (*trajectory)[first].pose.linear().col(0);
    const bool swapped = refits[size_t(segment)] ? false
                                                 : std::abs(shape_x.dot(pose_x)) <
                                                       std::abs(shape_x.dot(up.cross(pose_x)));
    const Vec2 half = swapped ? Vec2(shape.extent_m.y() / 2, shape.extent_m.x() / 2)
                              : Vec2(shape.extent_m.x() / 2, shape.extent_m.y() / 2);
    std::vector<CentreSample> samples;
    for (size_t i = first; i < end; ++i) {
      const Pose3& pose = (*trajectory)[i].pose;
      const ObjectPose& tracked = poses_[pose_index[i]];
      CentreSample sample{(*trajectory)[i].time_s,
                          Vec2(e1.dot(pose.translation()), e2.dot(pose.translation())),
                          std::nullopt, tracked.jumped};
      sample.measured =
          MeasureBoxCentre(tracked.points, tracked.camera_world, up, pose.linear().col(0), half,
                           pose.translation(), options_.face_centre_measure);
      sample.odometry_sigma_m = options_.face_centre_odometry_m;
      if (!tracked.points.empty()) {
        std::vector<double> sigmas;
        for (const RayPoint& p : tracked.points) sigmas.push_back(p.sigma_z_m);
        sample.odometry_sigma_m =
            std::max(sample.odometry_sigma_m,
                     options_.face_centre_odometry_sigmas * QuantileInPlace(sigmas, 0.5));
      }
      samples.push_back(sample);
    }
    const std::vector<Vec2> offsets = SmoothCentreOffsets(samples, model);
    for (size_t i = first; i < end; ++i) {
      const Vec2& o = offsets[i - first];
      (*trajectory)[i].pose.translation() += o.x() * e1 + o.y() * e2;
    }
  }
}

ObjectShape ObjectTrack::FinalShape(int segment, OriginMethod method) const {
  return Shape(segments_.at(size_t(segment)), method);
}

std::vector<bool> ObjectTrack::OnFloorSegments() const {
  // Per segment, the tilts of all its poses and of those near enough to count.
  std::vector<std::vector<double>> tilts(segments_.size()), near_tilts(segments_.size());
  const double max_sigma = options_.on_floor_max_sigma_z_m;
  for (const ObjectPose& p : poses_) {
    const Segment& segment = segments_[size_t(p.segment)];
    if (!segment.floor_ref) continue;
    const Pose3& start = poses_[size_t(segment.first_pose)].world_from_ref;
    const double tilt = TiltChange(p.world_from_ref, start, start.linear() * segment.floor_ref->up);
    tilts[size_t(p.segment)].push_back(tilt);
    if (max_sigma > 0 && p.sigma_z_m <= max_sigma) near_tilts[size_t(p.segment)].push_back(tilt);
  }
  for (size_t s = 0; s < segments_.size(); ++s) {
    if (!near_tilts[s].empty()) tilts[s] = near_tilts[s];
  }
  std::vector<bool> on_floor(segments_.size(), false);
  for (size_t s = 0; s < segments_.size(); ++s) {
    std::vector<double>& t = tilts[s];
    if (!options_.on_floor || !segments_[s].floor_ref || t.empty()) continue;
    on_floor[s] = QuantileInPlace(t, 0.9) <= options_.on_floor_max_tilt_deg * M_PI / 180;
  }
  return on_floor;
}

Trajectory ObjectTrack::Poses(OriginMethod method, bool online) const {
  return BuildPoses(method, online, nullptr);
}

bool ObjectTrack::LastSegmentShort() const {
  const Segment& last = segments_.back();
  return last.first_pose >= 0 && int(poses_.size()) - last.first_pose < options_.min_segment_poses;
}

bool ObjectTrack::TooShort(int segment) const {
  int poses = 0;
  for (const ObjectPose& p : poses_) poses += p.segment == segment;
  return poses < options_.min_segment_poses;
}

int ObjectTrack::LastOutputSegment() const {
  for (int s = int(segments_.size()) - 1; s >= 0; --s) {
    if (!TooShort(s) && FinalShape(s, OriginMethod::kBoxCentre).points > 0) return s;
  }
  return -1;
}

ObjectShape ObjectTrack::OutputShape(int segment) const {
  std::vector<std::optional<ObjectShape>> recentred;
  BuildPoses(OriginMethod::kBoxCentre, false, &recentred);
  const std::optional<ObjectShape>& refit = recentred.at(size_t(segment));
  return refit ? *refit : FinalShape(segment, OriginMethod::kBoxCentre);
}

Trajectory ObjectTrack::BuildPoses(OriginMethod method, bool online,
                                   std::vector<std::optional<ObjectShape>>* recentred) const {
  if (recentred) recentred->assign(segments_.size(), std::nullopt);
  std::vector<std::optional<Pose3>> final_ref_from_object;
  for (size_t s = 0; s < segments_.size(); ++s) {
    const ObjectShape shape = FinalShape(int(s), method);
    const bool too_short = !online && TooShort(int(s));
    final_ref_from_object.push_back(
        shape.points > 0 && !too_short ? std::optional(shape.ref_from_object) : std::nullopt);
  }
  const std::vector<bool> on_floor = OnFloorSegments();
  Trajectory trajectory;
  std::vector<size_t> pose_index;  // per trajectory pose, its poses_ entry
  int last_segment = -1;
  Mat3 continuation = Mat3::Identity();  // the segment's turn of the body axes
  for (const ObjectPose& p : poses_) {
    // No body frame without points: a segment that kept none (or, offline, one too short to
    // trust), or (online) a pose before its first points.
    const std::optional<Pose3>& final_frame = final_ref_from_object[size_t(p.segment)];
    if (!final_frame) continue;
    const ObjectShape& online_shape = p.online[int(method)];
    if (online && online_shape.points == 0) continue;
    const Pose3& ref_from_object = online ? online_shape.ref_from_object : *final_frame;
    Pose3 world_from_object = p.world_from_ref * ref_from_object;
    // Each segment has body axes of its own: turn them to continue the orientation the body
    // had last (it is assumed not to have turned in the gap); online, a box's heading may also
    // jump by a quarter turn from one fit to the next.
    const bool new_segment = p.segment != last_segment;
    const bool box_refit = online && method == OriginMethod::kBoxCentre;
    if (!trajectory.empty() && (new_segment || box_refit)) {
      continuation =
          ContinuedAxes(method, world_from_object.linear(), trajectory.back().pose.linear());
    } else if (new_segment) {
      continuation = Mat3::Identity();
    }
    world_from_object.linear() = world_from_object.linear() * continuation;
    if (on_floor[size_t(p.segment)]) {
      // Where this body frame was at the segment's first pose (the robot's pose there, as the
      // reference frame is that camera): a motion on the floor keeps its tilt and height.
      const Segment& segment = segments_[size_t(p.segment)];
      const Pose3& world_from_start_ref = poses_[size_t(segment.first_pose)].world_from_ref;
      Pose3 at_start = world_from_start_ref * ref_from_object;
      at_start.linear() = at_start.linear() * continuation;
      world_from_object = OnFloor(world_from_object, at_start,
                                  world_from_start_ref.linear() * segment.floor_ref->up);
    }
    trajectory.push_back({p.time_s, world_from_object});
    pose_index.push_back(size_t(&p - poses_.data()));
    last_segment = p.segment;
  }
  if (options_.face_heading && method == OriginMethod::kBoxCentre) {
    TurnOntoFaces(&trajectory, pose_index, on_floor, online);
    if (!online && options_.gap_turn_from_travel) TurnWithTravel(&trajectory, pose_index, on_floor);
    std::vector<std::optional<ObjectShape>> refits(segments_.size());
    if (!online && options_.face_heading_recentre) {
      refits = RecentreOnPoses(&trajectory, pose_index, on_floor);
    }
    if (!online && options_.face_centre) {
      MoveOntoFaceCentres(&trajectory, pose_index, on_floor, refits);
    }
    if (recentred) *recentred = std::move(refits);
  }
  return trajectory;
}

}  // namespace mmvo
