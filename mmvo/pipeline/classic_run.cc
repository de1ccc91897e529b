#include "mmvo/pipeline/classic_run.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "mmvo/io/atomic_dir.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/stopwatch.h"
#include "mmvo/io/text_file.h"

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

std::vector<LabelledFeature> StaticLabels(const StereoFrame& frame) {
  std::vector<LabelledFeature> labels;
  labels.reserve(frame.features.size());
  for (const FrameFeature& f : frame.features) labels.push_back({f.pixel.x(), f.pixel.y(), 0});
  return labels;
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

}  // namespace

double StageTimes::ProcessingMs() const {
  double sum = 0;
  for (const auto& [stage, ms] : total_ms) {
    if (stage != "read") sum += ms;
  }
  return sum;
}

nlohmann::json ClassicRunSummary::Json(const RunOptions& options,
                                       const std::filesystem::path& dataset) const {
  nlohmann::json json;
  json["mode"] = "classic";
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
  json["tracking_losses"] = nlohmann::json::array();
  for (const TrackingLoss& loss : losses) {
    json["tracking_losses"].push_back(
        {{"frame", loss.frame}, {"time_s", loss.time_s}, {"reason", loss.reason}});
  }
  return json;
}

ClassicRunSummary RunClassic(const StereoSequence& sequence, const std::filesystem::path& output,
                             const RunOptions& options, const ClassicRunRequest& request) {
  CheckOptions(options, "run options");
  if (request.max_frames == 0) throw std::invalid_argument("RunClassic: max_frames must not be 0");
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
  const Pose3 world_from_ref = sequence.start_pose().value_or(Pose3::Identity());
  ClassicRunSummary summary;
  Trajectory cam0;
  Image8 left, right;
  for (int i = 0; i < frames; ++i) {
    auto start = std::chrono::steady_clock::now();
    sequence.Load(i, &left, &right);
    summary.times.total_ms["read"] += MsSince(start);
    FrontendTimings frontend_times;
    const StereoFrame frame = frontend.Process(left, right, i, sequence.time_s(i), &frontend_times);
    const TrackResult track = odometry.Track(frame);
    AddTimes(frontend_times, track.timings, &summary.times);
    if (track.lost) summary.losses.push_back({i, frame.time_s, track.loss_reason});
    summary.keyframes += track.keyframe;
    summary.mean_features += double(frame.features.size()) / frames;
    summary.mean_stereo += double(frame.StereoCount()) / frames;
    summary.mean_inliers += double(track.inliers) / frames;
    cam0.push_back({frame.time_s, world_from_ref * track.ref_from_cam});
    if (request.write) WriteLabels(LabelPath(folder->staging(), i), StaticLabels(frame));
    if (request.progress) request.progress(i + 1, frames);
  }
  summary.frames = frames;
  summary.times.frames = frames;
  if (request.write) {
    WriteTum(folder->staging() / "cam0.tum", cam0);
    WriteTextFile(folder->staging() / "run.json",
                  summary.Json(options, sequence.folder()).dump(2) + "\n");
    folder->Commit();
  }
  return summary;
}

}  // namespace mmvo
