#include "mmvo/pipeline/sequence_run.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "mmvo/conversion/object_tracker.h"
#include "mmvo/io/atomic_dir.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/stopwatch.h"
#include "mmvo/io/text_file.h"
#include "mmvo/tracking/label_tracker.h"

namespace mmvo {
namespace {

void AddTimes(const FrontendTimings& f, const OdometryTimings& o, StageTimes* times) {
  times->total_ms["detect"] += f.detect_ms;
  times->total_ms["describe"] += f.describe_ms;
  times->total_ms["stereo"] += f.stereo_ms;
  times->total_ms["match"] += o.match_ms;
  times->total_ms["pnp"] += o.pnp_ms;
  times->total_ms["pose"] += o.pose_ms;
  times->total_ms["keyframe"] += o.keyframe_ms;
}

void AddTimes(const TrackerTimings& t, StageTimes* times) {
  times->total_ms["label_match"] += t.match_ms;
  times->total_ms["segmentation"] += t.segmentation_ms;
  times->total_ms["vote"] += t.vote_ms;
  times->total_ms["association"] += t.association_ms;
}

std::vector<LabelledFeature> Labelled(const StereoFrame& frame, const std::vector<int>& labels) {
  std::vector<LabelledFeature> out;
  out.reserve(frame.features.size());
  for (size_t f = 0; f < frame.features.size(); ++f) {
    out.push_back({frame.features[f].pixel.x(), frame.features[f].pixel.y(), labels[f]});
  }
  return out;
}

// The labels of a frame and the features the robot's odometry may use: the tracker's in multi
// mode, every feature static in classic mode.
class Labeller {
 public:
  Labeller(const StereoRig& rig, const RunOptions& options, RunMode mode) {
    if (mode == RunMode::kMulti) tracker_ = std::make_unique<LabelTracker>(rig, options.tracking);
  }
  // `ref_from_cam`: the robot's poses of the frames before this one.
  // `world_from_ref`: the start pose, when the dataset has one (the floor is world z = 0).
  FrameLabels Label(const StereoFrame& frame, const StereoOdometry& odometry,
                    const std::vector<Pose3>& ref_from_cam,
                    const std::optional<Pose3>& world_from_ref, StageTimes* times, int* keyframes) {
    if (!tracker_) {
      FrameLabels all;
      all.labels.assign(frame.features.size(), LabelRegistry::kStatic);
      all.static_usable.assign(frame.features.size(), 1);
      return all;
    }
    // How static points move from an earlier frame into this one, by the robot's own
    // constant-velocity prediction.
    const StaticPrediction prediction = [&](int earlier) -> std::optional<Pose3> {
      if (earlier < 0 || earlier >= int(ref_from_cam.size())) return std::nullopt;
      return odometry.PredictedRefFromCam().inverse() * ref_from_cam[earlier];
    };
    std::optional<GroundPlane> ground;
    if (world_from_ref) {
      ground = FloorInCamera(*world_from_ref * odometry.PredictedRefFromCam());
    }
    FrameLabels labels = tracker_->Process(frame, prediction, ground);
    AddTimes(labels.timings, times);
    *keyframes += labels.keyframe;
    return labels;
  }
  // The object labels still alive (multi mode).
  std::set<int> LiveObjects() const {
    std::set<int> live;
    if (!tracker_) return live;
    for (int label : tracker_->registry().Live()) {
      if (label != LabelRegistry::kStatic) live.insert(label);
    }
    return live;
  }
  // The confirmed labels: the ones a frame showed.
  std::map<int, LabelStats> Stats() const {
    std::map<int, LabelStats> shown;
    if (!tracker_) return shown;
    for (const auto& [label, s] : tracker_->registry().stats()) {
      if (s.confirmed) shown.emplace(label, s);
    }
    return shown;
  }

 private:
  std::unique_ptr<LabelTracker> tracker_;
};

// objects/<label>.tum as the options say, and every variant (origin method, offline or online)
// under object_variants/<method>_<update>/ for comparison.
void WriteObjects(const ObjectTracker& objects, const ObjectTrackerOptions& options,
                  const std::filesystem::path& folder) {
  for (OriginMethod method : {OriginMethod::kBoxCentre, OriginMethod::kSurfaceCentroid}) {
    for (bool online : {false, true}) {
      const std::filesystem::path variant =
          folder / "object_variants" /
          (OriginMethodName(method) + (online ? "_online" : "_offline"));
      std::filesystem::create_directories(variant);
      const bool chosen = method == options.Method() && online == options.Online();
      for (const auto& [label, trajectory] : objects.Trajectories(method, online)) {
        const std::string name = std::to_string(label) + ".tum";
        WriteTum(variant / name, trajectory);
        if (chosen) WriteTum(folder / "objects" / name, trajectory);
      }
    }
  }
}

std::map<int, ObjectSummary> ObjectSummaries(const ObjectTracker& objects) {
  std::map<int, ObjectSummary> out;
  for (const auto& [label, track] : objects.tracks()) {
    ObjectSummary& o = out[label];
    o.stats = track->stats();
    // The box of the newest segment the output keeps (a short last one is left out).
    if (const int segment = track->LastOutputSegment(); segment >= 0) {
      o.box = track->OutputShape(segment);
    }
    for (bool on_floor : track->OnFloorSegments()) o.on_floor_segments += on_floor;
  }
  return out;
}

// The object labels without a trajectory, and why (ObjectDropped).
std::map<int, ObjectDropped> DroppedObjects(const ObjectTracker& objects,
                                            const std::map<int, LabelStats>& labels) {
  std::map<int, ObjectDropped> out;
  const auto first_frame = [&](int label) {
    const auto s = labels.find(label);
    return s == labels.end() ? -1 : s->second.first_frame;
  };
  for (const auto& [label, frame] : objects.dropped()) out[label] = {"max_live_objects", frame};
  for (const auto& [label, track] : objects.tracks()) {
    if (track->stats().tracked == 0) out[label] = {"too_few_points", first_frame(label)};
  }
  return out;
}

// The output replaces what is there on success, so it must not be the dataset (or hold it),
// nor any folder that is not an earlier estimate.
void CheckOutputFolder(const std::filesystem::path& dataset, const std::filesystem::path& output) {
  namespace fs = std::filesystem;
  if (!fs::exists(output)) return;
  const fs::path out = fs::canonical(output), data = fs::canonical(dataset);
  const auto [end, _] = std::mismatch(out.begin(), out.end(), data.begin(), data.end());
  if (end == out.end()) {
    throw std::invalid_argument(output.string() + ": is or contains the dataset " +
                                dataset.string() + "; choose another output folder");
  }
  const bool estimate = fs::exists(output / "cam0.tum") || fs::exists(output / "run.json");
  if (!fs::is_directory(output) || (!fs::is_empty(output) && !estimate)) {
    throw std::invalid_argument(output.string() +
                                ": exists and is not an estimate folder (no cam0.tum or "
                                "run.json); remove it or choose another output folder");
  }
}

void CheckImageSize(const StereoRig& rig, int frame, const Image8& left, const Image8& right) {
  for (const Image8* image : {&left, &right}) {
    if (image->width != rig.left.width || image->height != rig.left.height) {
      throw std::invalid_argument(
          "RunSequence: frame " + std::to_string(frame) + " gave a " +
          std::to_string(image->width) + "x" + std::to_string(image->height) + " image, expected " +
          std::to_string(rig.left.width) + "x" + std::to_string(rig.left.height));
    }
  }
}

}  // namespace

double StageTimes::ProcessingMs() const {
  double sum = 0;
  for (const auto& [stage, ms] : total_ms) {
    if (stage != "read") sum += ms;
  }
  return sum;
}

const std::string& RunModeName(RunMode mode) {
  static const std::string multi = "multi", classic = "classic";
  return mode == RunMode::kMulti ? multi : classic;
}

RunMode ParseRunMode(const std::string& name) {
  if (name == "multi") return RunMode::kMulti;
  if (name == "classic") return RunMode::kClassic;
  throw std::invalid_argument("unknown mode '" + name + "': expected multi or classic");
}

nlohmann::json RunSummary::Json(const RunOptions& options,
                                const std::filesystem::path& dataset) const {
  nlohmann::json json;
  json["mode"] = RunModeName(mode);
  json["dataset"] = dataset.string();
  json["frames"] = frames;
  json["keyframes"] = keyframes;
  json["config"] = RunOptionsJson(options);
  nlohmann::json per_frame = nlohmann::json::object(), total = nlohmann::json::object();
  for (const auto& [stage, ms] : times.total_ms) {
    total[stage] = ms;
    per_frame[stage] = frames > 0 ? ms / frames : 0.0;
  }
  json["ms_per_stage"] = per_frame;
  json["total_ms_per_stage"] = total;
  const double processing_ms = times.ProcessingMs();
  json["fps"] = processing_ms > 0 ? 1000.0 * frames / processing_ms : 0.0;
  json["counts"] = {{"mean_features", mean_features},
                    {"mean_stereo_matches", mean_stereo},
                    {"mean_pose_inliers", mean_inliers}};
  if (mode == RunMode::kMulti) {
    json["label_keyframes"] = label_keyframes;
    json["counts"]["mean_unlabelled"] = mean_unlabelled;
    json["labels"] = nlohmann::json::object();
    for (const auto& [label, s] : labels) {
      json["labels"][std::to_string(label)] = {{"first_frame", s.first_frame},
                                               {"last_frame", s.last_frame},
                                               {"keyframes", s.keyframes},
                                               {"points", s.points},
                                               {"retired", s.retired}};
    }
    json["objects"] = nlohmann::json::object();
    for (const auto& [label, o] : objects) {
      const ObjectTrackStats& s = o.stats;
      json["objects"][std::to_string(label)] = {
          {"first_frame", s.first_frame},
          {"last_frame", s.last_frame},
          {"tracked_frames", s.tracked},
          {"gap_frames", s.gaps},
          {"relocalisations", s.relocalisations},
          {"segments", s.segments},
          {"on_floor_segments", o.on_floor_segments},
          {"gated_features", s.gated_features},
          {"ms", s.ms},
          {"box_extent_m", {o.box.extent_m.x(), o.box.extent_m.y(), o.box.extent_m.z()}},
          {"box_extent_seen", {o.box.seen_x, o.box.seen_y}},
          {"box_points", o.box.points}};
    }
    json["objects_dropped"] = nlohmann::json::object();
    for (const auto& [label, d] : objects_dropped) {
      json["objects_dropped"][std::to_string(label)] = {{"reason", d.reason},
                                                        {"first_frame", d.first_frame}};
    }
  }
  json["tracking_losses"] = nlohmann::json::array();
  for (const TrackingLoss& loss : losses) {
    json["tracking_losses"].push_back(
        {{"frame", loss.frame}, {"time_s", loss.time_s}, {"reason", loss.reason}});
  }
  return json;
}

RunSummary RunSequence(const StereoSequence& sequence, const std::filesystem::path& output,
                       const RunOptions& options, const RunRequest& request) {
  CheckOptions(options, "run options");
  if (request.max_frames == 0) throw std::invalid_argument("RunSequence: max_frames must not be 0");
  const int frames =
      request.max_frames < 0 ? sequence.size() : std::min(request.max_frames, sequence.size());
  std::optional<AtomicDirectory> folder;
  if (request.write) {
    CheckOutputFolder(sequence.folder(), output);
    folder.emplace(output);
    std::filesystem::create_directories(folder->staging() / "labels");
    std::filesystem::create_directories(folder->staging() / "objects");
  }
  const StereoFrontend frontend(sequence.rig(), options.frontend);
  StereoOdometry odometry(sequence.rig(), options.odometry);
  Labeller labeller(sequence.rig(), options, request.mode);
  std::optional<ObjectTracker> objects;
  std::optional<FocusRegions> focus;
  if (request.mode == RunMode::kMulti) {
    objects.emplace(sequence.rig(), options.objects);
    focus.emplace(options.tracking.focus);
  }
  const Pose3 world_from_ref = sequence.start_pose().value_or(Pose3::Identity());
  RunSummary summary;
  summary.mode = request.mode;
  Trajectory cam0;
  std::vector<Pose3> ref_from_cam;
  Image8 left, right;
  for (int i = 0; i < frames; ++i) {
    const double processing_before_ms = summary.times.ProcessingMs();
    auto start = std::chrono::steady_clock::now();
    if (request.images) {
      request.images->Load(i, &left, &right);
      CheckImageSize(sequence.rig(), i, left, right);
    } else {
      sequence.Load(i, &left, &right);
    }
    summary.times.total_ms["read"] += MsSince(start);
    FrontendTimings frontend_times;
    const StereoFrame frame = frontend.Process(left, right, i, sequence.time_s(i), &frontend_times,
                                               focus ? focus->Regions() : std::vector<PixelRect>{});
    const FrameLabels labels = labeller.Label(frame, odometry, ref_from_cam, sequence.start_pose(),
                                              &summary.times, &summary.label_keyframes);
    if (focus) focus->Update(frame, labels.labels, labeller.LiveObjects(), left.width, left.height);
    // The robot's odometry sees the static world only (classic mode: every feature).
    const TrackResult track =
        odometry.Track(frame, request.mode == RunMode::kMulti ? &labels.static_usable : nullptr);
    AddTimes(frontend_times, track.timings, &summary.times);
    if (track.lost) summary.losses.push_back({i, frame.time_s, track.loss_reason});
    summary.keyframes += track.keyframe;
    summary.mean_features += double(frame.features.size()) / frames;
    summary.mean_stereo += double(frame.StereoCount()) / frames;
    summary.mean_inliers += double(track.inliers) / frames;
    summary.mean_unlabelled +=
        double(std::count(labels.labels.begin(), labels.labels.end(), LabelRegistry::kNoLabel)) /
        frames;
    ref_from_cam.push_back(track.ref_from_cam);
    const Pose3 world_from_cam = world_from_ref * track.ref_from_cam;
    cam0.push_back({frame.time_s, world_from_cam});
    if (objects) {
      const auto objects_start = std::chrono::steady_clock::now();
      const std::optional<GroundPlane> floor =
          sequence.start_pose() ? std::optional(FloorInCamera(world_from_cam)) : std::nullopt;
      objects->Process(frame, labels.labels, labeller.LiveObjects(), world_from_cam, floor);
      summary.times.total_ms["objects"] += MsSince(objects_start);
    }
    if (request.write) {
      WriteLabels(LabelPath(folder->staging(), i), Labelled(frame, labels.labels));
    }
    summary.times.frame_ms.push_back(summary.times.ProcessingMs() - processing_before_ms);
    summary.times.frame_objects.push_back(
        request.mode == RunMode::kMulti ? int(labeller.LiveObjects().size()) : 0);
    if (request.progress) request.progress(i + 1, frames);
  }
  summary.frames = frames;
  summary.times.frames = frames;
  summary.labels = labeller.Stats();
  if (objects) {
    summary.objects = ObjectSummaries(*objects);
    summary.objects_dropped = DroppedObjects(*objects, summary.labels);
  }
  if (request.write) {
    WriteTum(folder->staging() / "cam0.tum", cam0);
    if (objects) WriteObjects(*objects, options.objects, folder->staging());
    WriteTextFile(folder->staging() / "run.json",
                  summary.Json(options, sequence.folder()).dump(2) + "\n");
    folder->Commit();
  }
  return summary;
}

}  // namespace mmvo
