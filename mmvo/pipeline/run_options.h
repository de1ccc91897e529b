// Everything a run of the pipeline can be configured with, as one options struct, and its YAML
// form: `mmvo run --config FILE` reads a (partial) YAML file onto the defaults, strictly (an
// unknown key, a wrong type or an invalid value is an error naming the file, line and key),
// and `--print-config` writes the complete YAML of what a run uses.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "mmvo/conversion/object_tracker.h"
#include "mmvo/frontend/stereo_frame.h"
#include "mmvo/odometry/stereo_odometry.h"
#include "mmvo/tracking/label_tracker.h"

namespace mmvo {

struct RunOptions {
  FrontendOptions frontend;      // corners, descriptors, stereo matching
  OdometryOptions odometry;      // the robot's odometry: matching, key frames, bundle adjustment
  LabelTrackerOptions tracking;  // motion labels (multi mode): key frames, segmentation, votes
  ObjectTrackerOptions objects;  // every object's odometry and body frame (multi mode)
  std::string Check() const;     // empty when valid
};

// Reads `path` onto `options` (keys not given keep their value). Throws InputError
// "FILE:LINE:COLUMN: key 'a.b': expected ..." for bad content, or for values Check() rejects.
void LoadRunOptions(const std::filesystem::path& path, RunOptions* options);
// The complete YAML of `options`, one key per field, with the same nesting LoadRunOptions reads.
std::string RunOptionsYaml(const RunOptions& options);
// The same as nested JSON (run.json's "config").
nlohmann::ordered_json RunOptionsJson(const RunOptions& options);

}  // namespace mmvo
