// A whole run of the pipeline over a stereo sequence (`mmvo run`), in one of two modes:
// - multi (the paper's method): persistent motion labels for every feature (mmvo/tracking),
//   and the robot's stereo odometry on the features of the static label only;
// - classic (the paper's "traditional" baseline): one stereo odometry for the whole image,
//   every feature labelled 0 (static).
// Writes the estimate folder of docs/formats.md ('Estimate folder') atomically and measures the
// time of every stage.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mmvo/conversion/object_track.h"
#include "mmvo/pipeline/run_options.h"
#include "mmvo/pipeline/stereo_sequence.h"
#include "mmvo/tracking/label_registry.h"

namespace mmvo {

enum class RunMode { kMulti, kClassic };

const std::string& RunModeName(RunMode mode);  // "multi", "classic"
// Throws std::invalid_argument naming the modes for any other name.
RunMode ParseRunMode(const std::string& name);

struct TrackingLoss {
  int frame = 0;
  double time_s = 0;
  std::string reason;
};

// Milliseconds per stage summed over the frames processed; the stage names are those of
// run.json and `mmvo bench run`: read, detect, describe, stereo, match, pnp, pose, keyframe, and
// in multi mode label_match, segmentation, vote, association and objects.
struct StageTimes {
  std::map<std::string, double> total_ms;
  int frames = 0;
  std::vector<double> frame_ms;    // per frame, the processing stages' time (all but read) [ms]
  std::vector<int> frame_objects;  // per frame, the object labels live after it (multi mode)
  double ProcessingMs() const;     // all stages but reading the images
};

// One object label's odometry over the run (multi mode).
struct ObjectSummary {
  ObjectTrackStats stats;
  ObjectShape box;            // the box_centre body frame of its last segment, from all its points
  int on_floor_segments = 0;  // segments whose poses were taken as moving on the floor
};

// An object label that got no trajectory, and why: "max_live_objects" (as many others had an
// odometry when it was born) or "too_few_points" (never min_features features in a frame).
struct ObjectDropped {
  std::string reason;
  int first_frame = -1;  // the label's first frame
};

struct RunSummary {
  RunMode mode = RunMode::kMulti;
  int frames = 0;
  int keyframes = 0;        // key frames of the robot's odometry
  int label_keyframes = 0;  // key frames of the label tracker (multi mode)
  std::vector<TrackingLoss> losses;
  StageTimes times;
  double mean_features = 0, mean_stereo = 0, mean_inliers = 0;
  double mean_unlabelled = 0;                    // features per frame without a label (multi mode)
  std::map<int, LabelStats> labels;              // per motion label (multi mode)
  std::map<int, ObjectSummary> objects;          // per object label with an odometry (multi mode)
  std::map<int, ObjectDropped> objects_dropped;  // per object label without a trajectory
  nlohmann::json Json(const RunOptions& options, const std::filesystem::path& dataset) const;
};

// Progress callback: frames done of total.
using RunProgress = std::function<void(int done, int total)>;

struct RunRequest {
  RunMode mode = RunMode::kMulti;
  int max_frames = -1;   // process only the first N frames (-1: all)
  bool write = true;     // false: measure only (mmvo bench run), nothing written
  RunProgress progress;  // optional
  // The images, frame by frame; null: the sequence's PNGs. Either way the same frames give the
  // same estimate.
  StereoImages* images = nullptr;
};

// Runs the sequence; when request.write, writes `output` (cam0.tum, labels/, objects/, run.json)
// and replaces it only when complete. Throws std::invalid_argument for invalid options or an
// output that is (or holds) the dataset or is not an earlier estimate folder.
RunSummary RunSequence(const StereoSequence& sequence, const std::filesystem::path& output,
                       const RunOptions& options, const RunRequest& request);

}  // namespace mmvo
