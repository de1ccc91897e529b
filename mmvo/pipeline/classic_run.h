// Classic stereo VO over a whole sequence (`mmvo run --mode classic`): one StereoOdometry for
// the whole image, every feature labelled 0 (static). Writes the estimate folder
// (docs/formats.md, section 'Estimate folder') atomically, and measures the time of every stage.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mmvo/pipeline/run_options.h"
#include "mmvo/pipeline/stereo_sequence.h"

namespace mmvo {

struct TrackingLoss {
  int frame = 0;
  double time_s = 0;
  std::string reason;
};

// Milliseconds per stage summed over the frames processed; the stage names are those of
// run.json and `mmvo bench run`: read, detect, describe, stereo, match, pnp, pose, keyframe.
struct StageTimes {
  std::map<std::string, double> total_ms;
  int frames = 0;
  double ProcessingMs() const;  // all stages but reading the images
};

struct ClassicRunSummary {
  int frames = 0;
  int keyframes = 0;
  std::vector<TrackingLoss> losses;
  StageTimes times;
  double mean_features = 0, mean_stereo = 0, mean_inliers = 0;
  nlohmann::json Json(const RunOptions& options, const std::filesystem::path& dataset) const;
};

// Progress callback: frames done of total.
using RunProgress = std::function<void(int done, int total)>;

struct ClassicRunRequest {
  int max_frames = -1;   // process only the first N frames (-1: all)
  bool write = true;     // false: measure only (mmvo bench run), nothing written
  RunProgress progress;  // optional
};

// Runs the sequence; when request.write, writes `output` (cam0.tum, labels/, run.json) and
// replaces it only when complete.
ClassicRunSummary RunClassic(const StereoSequence& sequence, const std::filesystem::path& output,
                             const RunOptions& options, const ClassicRunRequest& request);

}  // namespace mmvo
