#include "mmvo/eval/evaluate.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mmvo/eval/apparent_motion.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/frame_files.h"
#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

Trajectory ReadRequired(const fs::path& path, const char* what) {
  if (!fs::exists(path)) throw InputError(path.string() + ": missing (" + what + ")");
  return ReadTum(path);
}

// A string key of a JSON file, or "" when the file, the key or its type is missing: the
// dataset's meta.json names its scenario, the estimate's run.json its mode.
std::string StringKey(const fs::path& file, const char* key) {
  std::ifstream in(file);
  if (!in) return "";
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

// Ground-truth mover trajectories by id, from gt/objects/<id>.tum.
std::map<int, Trajectory> TruthObjects(const fs::path& dataset) {
  std::map<int, Trajectory> objects;
  const fs::path folder = dataset / "gt" / "objects";
  if (!fs::is_directory(folder)) return objects;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".tum") continue;
    objects[std::stoi(entry.path().stem().string())] = ReadTum(entry.path());
  }
  return objects;
}

// Each mover's box size from gt/objects.yaml (docs/formats.md); none when the file is missing.
std::map<int, Vec3> TruthSizes(const fs::path& dataset) {
  std::map<int, Vec3> sizes;
  const fs::path path = dataset / "gt" / "objects.yaml";
  if (!fs::exists(path)) return sizes;
  try {
    const YAML::Node objects = YAML::LoadFile(path.string())["objects"];
    if (!objects.IsSequence()) throw InputError(path.string() + ": expected a list under objects:");
    for (const YAML::Node& object : objects) {
      const YAML::Node size = object["size"];
      if (!size.IsSequence() || size.size() != 3) {
        throw InputError(path.string() + ":" + std::to_string(object.Mark().line + 1) +
                         ": a mover's size must be 3 numbers [m]");
      }
      sizes[object["id"].as<int>()] =
          Vec3(size[0].as<double>(), size[1].as<double>(), size[2].as<double>());
    }
  } catch (const YAML::Exception& error) {
    throw InputError(path.string() + ":" + std::to_string(error.mark.line + 1) + ": " + error.msg);
  }
  return sizes;
}

// Marks in each frame the movers whose motion shows in the images (apparent_motion.h), from the
// ground truth of the robot and the movers, their boxes and the dataset's calib.txt. Without a
// calib.txt no mover is marked: detection then counts from first visibility.
void MarkMoving(const fs::path& dataset, const Trajectory& truth,
                const std::map<int, Trajectory>& objects, const ApparentMotionOptions& options,
                std::vector<LabelledFrame>* frames) {
  const fs::path calib = dataset / "calib.txt";
  if (frames->empty() || !fs::exists(calib)) return;
  const StereoRig rig = ReadKittiCalib(calib, 0, 0);  // the image size is not needed here
  const std::map<int, Vec3> sizes = TruthSizes(dataset);
  for (const auto& [id, trajectory] : objects) {
    const auto size = sizes.find(id);
    const std::vector<double> motion_px =
        ApparentMotionPx(truth, trajectory, size != sizes.end() ? size->second : Vec3::Zero(), rig,
                         options.window_s);
    for (LabelledFrame& f : *frames) {
      if (motion_px[f.frame] >= options.min_px) f.moving.insert(id);
    }
  }
}

fs::path InstancePath(const fs::path& dataset, int frame) {
  return dataset / "gt" / "instance_0" / FrameFileName(frame, ".png");
}

// Every frame's labelled features with their instances, and the movers' visible frame times.
std::vector<LabelledFrame> ReadFrames(const fs::path& dataset, const fs::path& estimate,
                                      const Trajectory& truth, Evaluation& e) {
  std::vector<LabelledFrame> frames;
  for (int i = 0; i < int(truth.size()); ++i) {
    const fs::path instance_path = InstancePath(dataset, i);
    if (!fs::exists(instance_path)) continue;  // a --gt-only dataset: no segmentation
    const fs::path labels = LabelPath(estimate, i);
    std::vector<LabelledFeature> features;
    if (fs::exists(labels)) features = ReadLabels(labels), ++e.frames_with_labels;
    frames.push_back(AttachInstances(i, features, ReadPng16(instance_path)));
  }
  return frames;
}

// Why there is nothing to evaluate the labels against, or "" when there is.
std::string NotEvaluatedBecause(const std::vector<LabelledFrame>& frames, const fs::path& estimate,
                                int frames_with_labels) {
  if (frames.empty()) return "no gt/instance_0/ in the dataset";
  if (!fs::is_directory(estimate / "labels")) return "no labels/";
  if (frames_with_labels == 0) return "no labels/ file for a frame of gt/instance_0/";
  return "";
}

}  // namespace

Evaluation Evaluate(const fs::path& dataset, const fs::path& estimate,
                    const EvaluationOptions& options) {
  CheckOptions(options, "eval options");
  Evaluation e;
  e.dataset = dataset.string();
  e.estimate = estimate.string();
  e.scenario = StringKey(dataset / "meta.json", "scenario");
  e.mode = StringKey(estimate / "run.json", "mode");
  const Trajectory truth = ReadRequired(dataset / "gt" / "cam0.tum", "ground truth of the robot");
  const EstimateFolder folder = ReadEstimateFolder(estimate, options.objects);
  if (!fs::exists(estimate / "cam0.tum")) {
    throw InputError((estimate / "cam0.tum").string() + ": missing (the robot's estimate)");
  }
  e.frames = int(truth.size());
  e.robot = EvaluateTrajectory(truth, folder.cam0, options.match);
  std::vector<LabelledFrame> frames = ReadFrames(dataset, estimate, truth, e);
  e.movers_in_view.assign(size_t(e.frames), -1);
  for (const LabelledFrame& f : frames) {
    if (f.frame >= 0 && f.frame < e.frames)
      e.movers_in_view[size_t(f.frame)] = int(f.visible.size());
  }
  const std::map<int, Trajectory> objects = TruthObjects(dataset);
  MarkMoving(dataset, truth, objects, options.detect, &frames);
  e.segmentation_not_evaluated = NotEvaluatedBecause(frames, estimate, e.frames_with_labels);
  std::map<int, int> label_of_mover;  // no label for any mover without a segmentation
  if (e.segmentation_not_evaluated.empty()) {
    e.segmentation = EvaluateSegmentation(frames);
    if (e.segmentation->features == 0) {
      e.segmentation.reset();
      e.segmentation_not_evaluated =
          "no labelled feature to compare (empty label files, or all on instance boundaries)";
    } else {
      for (const auto& [label, id] : e.segmentation->instance_of_label) {
        if (id != 0) label_of_mover[id] = label;
      }
    }
  }
  for (const auto& [id, trajectory] : objects) {
    ObjectEvaluation object;
    object.gt_id = id;
    std::vector<double> visible;
    for (const LabelledFrame& f : frames) {
      if (f.visible.count(id)) visible.push_back(truth[f.frame].time_s);
    }
    const auto match = label_of_mover.find(id);
    const auto estimate_of =
        match == label_of_mover.end() ? folder.objects.end() : folder.objects.find(match->second);
    if (match != label_of_mover.end()) object.label = match->second;
    object.metrics = EvaluateObject(
        trajectory, estimate_of == folder.objects.end() ? Trajectory{} : estimate_of->second,
        visible, e.robot.distance_m, options.match);
    e.objects.push_back(object);
  }
  return e;
}

}  // namespace mmvo
