#include "mmvo/odometry/stereo_odometry.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "mmvo/io/stopwatch.h"

namespace mmvo {
namespace {

// Matches within `threshold_px` of their projection under cam_from_ref.
int CountWithin(const std::vector<Vec3>& points_ref, const std::vector<Vec2>& pixels,
                const PinholeCamera& camera, const Pose3& cam_from_ref, double threshold_px) {
  int count = 0;
  for (size_t i = 0; i < points_ref.size(); ++i) {
    const Vec3 p = cam_from_ref * points_ref[i];
    if (p.z() > 0 && (camera.Project(p) - pixels[i]).norm() <= threshold_px) ++count;
  }
  return count;
}

}  // namespace

std::string OdometryOptions::Check() const {
  if (std::string e = match.Check(); !e.empty()) return "match: " + e;
  if (std::string e = pnp.Check(); !e.empty()) return "pnp: " + e;
  if (std::string e = adjustment.Check(); !e.empty()) return "adjustment: " + e;
  if (std::string e = map.Check(); !e.empty()) return "map: " + e;
  if (!(wide_radius_px >= match.radius_px)) return "wide_radius_px must be >= match.radius_px";
  if (min_matches_narrow < 0 || min_inliers < 6) {
    return "min_matches_narrow must be >= 0 and min_inliers >= 6";
  }
  if (keyframe_interval < 1 || keyframe_min_matches < 0) {
    return "keyframe_interval must be >= 1 and keyframe_min_matches >= 0";
  }
  if (keyframe_min_interval < 1 || keyframe_min_interval > keyframe_interval) {
    return "keyframe_min_interval must be in [1, keyframe_interval]";
  }
  if (restart_on_loss != 0 && restart_on_loss != 1) return "restart_on_loss must be 0 or 1";
  return "";
}

StereoOdometry::StereoOdometry(const StereoRig& rig, const OdometryOptions& options)
    : rig_(rig), options_(options), map_(options.map) {
  CheckOptions(options, "odometry options");
}

StereoOdometry::Matches StereoOdometry::MatchLocalMap(const StereoFrame& frame,
                                                      const Pose3& cam_from_ref,
                                                      const std::vector<uint8_t>& usable,
                                                      int* visible) {
  std::vector<ProjectedPoint> projected;
  std::vector<int> ids;
  const PinholeCamera& camera = rig_.left;
  for (auto& [id, point] : map_.mutable_points()) {
    const Vec3 p = cam_from_ref * point.position_ref;
    if (p.z() < options_.map.min_depth_m) continue;
    const Vec2 pixel = camera.Project(p);
    if (!camera.Contains(pixel)) continue;
    point.visible++;
    projected.push_back({pixel, pixel.x() - rig_.Disparity(p.z()), point.descriptor});
    ids.push_back(id);
  }
  *visible = int(ids.size());
  auto run = [&](double radius) {
    ProjectionMatchOptions match = options_.match;
    match.radius_px = radius;
    const std::vector<int> found = MatchByProjection(frame, projected, match, &usable);
    Matches m;
    for (size_t i = 0; i < found.size(); ++i) {
      if (found[i] < 0) continue;
      m.point_ids.push_back(ids[i]);
      m.features.push_back(found[i]);
    }
    return m;
  };
  Matches matches = run(options_.match.radius_px);
  if (int(matches.features.size()) < options_.min_matches_narrow) {
    matches = run(options_.wide_radius_px);
  }
  return matches;
}

Pose3 StereoOdometry::RobustStart(const Matches& matches, const StereoFrame& frame,
                                  const Pose3& predicted_cam_from_ref, int* pnp_inliers) const {
  std::vector<Vec3> points;
  std::vector<Vec2> pixels;
  for (size_t i = 0; i < matches.features.size(); ++i) {
    points.push_back(map_.points().at(matches.point_ids[i]).position_ref);
    pixels.push_back(frame.features[matches.features[i]].pixel);
  }
  const PnpResult pnp = SolvePnpUsac(points, pixels, rig_.left, options_.pnp);
  *pnp_inliers = int(pnp.inliers.size());
  if (!pnp.ok) return predicted_cam_from_ref;
  // Start from whichever pose explains more matches: the prediction is the better start when
  // the matches are few or PnP found a degenerate solution.
  const double threshold = options_.pnp.threshold_px;
  const int with_pnp = CountWithin(points, pixels, rig_.left, pnp.cam_from_ref, threshold);
  const int with_prediction =
      CountWithin(points, pixels, rig_.left, predicted_cam_from_ref, threshold);
  return with_pnp > with_prediction ? pnp.cam_from_ref : predicted_cam_from_ref;
}

void StereoOdometry::Restart(const StereoFrame& frame, const Pose3& ref_from_cam,
                             const std::vector<uint8_t>& usable, TrackResult* result) {
  map_.Clear();
  map_.AddKeyFrame(frame, ref_from_cam.inverse(), {}, usable);
  started_ = true;
  restarted_blind_ = int(map_.points().size()) < options_.min_inliers;
  frames_since_keyframe_ = 0;
  last_ref_from_cam_ = ref_from_cam;
  result->ref_from_cam = ref_from_cam;
  result->keyframe = true;
  result->initialised = true;
}

std::vector<TrackedFeature> StereoOdometry::RefinePose(const Matches& matches,
                                                       const StereoFrame& frame,
                                                       const PosePrior* prior, Pose3* cam_from_ref,
                                                       TrackResult* result) {
  std::vector<PoseObservation> observations;
  for (size_t i = 0; i < matches.features.size(); ++i) {
    const FrameFeature& f = frame.features[matches.features[i]];
    observations.push_back(
        {map_.points().at(matches.point_ids[i]).position_ref, {f.pixel, f.u_right}});
  }
  const std::vector<bool> inlier =
      OptimizePose(rig_, observations, options_.adjustment, cam_from_ref, prior);
  // Point ids grow without bound over a run, so look them up in a sorted list.
  std::vector<int> observed_by_last;
  for (const KeyFrameObservation& obs : map_.last_keyframe().observations) {
    observed_by_last.push_back(obs.point);
  }
  std::sort(observed_by_last.begin(), observed_by_last.end());
  std::vector<TrackedFeature> tracked;
  for (size_t i = 0; i < inlier.size(); ++i) {
    if (!inlier[i]) continue;
    const int id = matches.point_ids[i];
    tracked.push_back({matches.features[i], id});
    result->inlier_features.push_back(matches.features[i]);
    map_.mutable_points().at(id).found++;
    if (std::binary_search(observed_by_last.begin(), observed_by_last.end(), id)) {
      ++result->matched_last_keyframe;
    }
  }
  result->inliers = int(tracked.size());
  return tracked;
}

void StereoOdometry::Accept(const StereoFrame& frame, const Pose3& cam_from_ref,
                            const std::vector<TrackedFeature>& tracked,
                            const std::vector<uint8_t>& usable, const PosePrior* prior,
                            TrackResult* result) {
  ++frames_since_keyframe_;
  result->keyframe = frames_since_keyframe_ >= options_.keyframe_interval ||
                     (result->matched_last_keyframe < options_.keyframe_min_matches &&
                      frames_since_keyframe_ >= options_.keyframe_min_interval);
  result->ref_from_cam = cam_from_ref.inverse();
  if (result->keyframe) {
    const auto start = std::chrono::steady_clock::now();
    map_.AddKeyFrame(frame, cam_from_ref, tracked, usable);
    result->ref_from_cam = map_.Optimize(rig_, options_.adjustment, prior).inverse();
    frames_since_keyframe_ = 0;
    result->timings.keyframe_ms = MsSince(start);
  }
  previous_cam_from_cam_ = last_ref_from_cam_.inverse() * result->ref_from_cam;
  last_ref_from_cam_ = result->ref_from_cam;
}

TrackResult StereoOdometry::Track(const StereoFrame& frame,
                                  const std::vector<uint8_t>* usable_feature,
                                  const Pose3* start_ref_from_cam, const PosePrior* prior) {
  const std::vector<uint8_t> all(frame.features.size(), 1);
  const std::vector<uint8_t>& usable = usable_feature ? *usable_feature : all;
  if (usable.size() != frame.features.size()) {
    throw std::invalid_argument("StereoOdometry::Track: one usable flag per feature expected");
  }
  TrackResult result;
  if (!started_) {
    Restart(frame, Pose3::Identity(), usable, &result);
    return result;
  }
  if (start_ref_from_cam) previous_cam_from_cam_ = Pose3::Identity();
  const Pose3 predicted_ref_from_cam = start_ref_from_cam ? *start_ref_from_cam
                                       : prior            ? prior->cam_from_ref.inverse()
                                                          : PredictedRefFromCam();
  if (restarted_blind_) {
    // The last restart found too few points (a blank view): start again from this frame at
    // the predicted pose; the loss was already reported.
    Restart(frame, predicted_ref_from_cam, usable, &result);
    return result;
  }
  auto lose = [&](const std::string& reason) {
    if (start_ref_from_cam) {
      // The pose was found otherwise, but the map does not match there: it starts again there.
      Restart(frame, *start_ref_from_cam, usable, &result);
      return result;
    }
    // Chain a fresh map onto the predicted pose: the trajectory continues, with the error of
    // one predicted step. Or keep the map for a pose found otherwise.
    if (options_.restart_on_loss) {
      Restart(frame, predicted_ref_from_cam, usable, &result);
    } else {
      result.ref_from_cam = predicted_ref_from_cam;
    }
    result.lost = true;
    result.loss_reason = reason;
    return result;
  };
  auto start = std::chrono::steady_clock::now();
  const Matches matches =
      MatchLocalMap(frame, predicted_ref_from_cam.inverse(), usable, &result.visible_points);
  result.matches = int(matches.features.size());
  result.timings.match_ms = MsSince(start);
  if (result.matches < options_.min_inliers) {
    return lose("only " + std::to_string(result.matches) + " map points matched");
  }
  start = std::chrono::steady_clock::now();
  Pose3 cam_from_ref =
      RobustStart(matches, frame, predicted_ref_from_cam.inverse(), &result.pnp_inliers);
  result.timings.pnp_ms = MsSince(start);
  start = std::chrono::steady_clock::now();
  const std::vector<TrackedFeature> tracked =
      RefinePose(matches, frame, prior, &cam_from_ref, &result);
  result.timings.pose_ms = MsSince(start);
  if (result.inliers < options_.min_inliers) {
    return lose("only " + std::to_string(result.inliers) + " pose inliers");
  }
  Accept(frame, cam_from_ref, tracked, usable, prior, &result);
  return result;
}

}  // namespace mmvo
