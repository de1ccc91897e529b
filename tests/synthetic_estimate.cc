#include "tests/synthetic_estimate.h"

#include <cmath>
#include <cstdio>

#include "mmvo/io/check_options.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"
#include "mmvo/io/trajectory.h"

namespace mmvo::testing {

namespace fs = std::filesystem;

namespace {

void WriteRobot(const fs::path& dataset, const fs::path& out, const SyntheticEstimateOptions& o) {
  Trajectory cam = ReadTum(dataset / "gt" / "cam0.tum");
  if (cam.empty()) return;
  const Pose3 first = cam.front().pose;
  for (size_t i = 1; i < cam.size(); ++i) {
    const double yaw = o.robot_yaw_drift_deg_s * M_PI / 180 * (cam[i].time_s - cam[0].time_s);
    const Pose3 drift = MakePose(AxisAngle(Vec3::UnitZ(), yaw), Vec3::Zero());
    cam[i].pose = first * drift * first.inverse() * cam[i].pose;
    cam[i].pose.translation() += Vec3(o.robot_offset_m, 0, 0);
  }
  WriteTum(out / "cam0.tum", cam);
}

void WriteObjects(const fs::path& dataset, const fs::path& out, const SyntheticEstimateOptions& o) {
  if (!fs::is_directory(dataset / "gt" / "objects")) return;
  const Pose3 body = MakePose(AxisAngle(Vec3(1, 1, 0), o.body_rotation_rad), Vec3::Zero());
  for (const auto& entry : fs::directory_iterator(dataset / "gt" / "objects")) {
    Trajectory object = ReadTum(entry.path());
    for (auto& p : object) {
      p.pose = p.pose * body;
      p.pose.translation() += Vec3(o.object_offset_m, 0, 0);
    }
    const int label = std::stoi(entry.path().stem().string()) + o.label_offset;
    WriteTum(out / "objects" / (std::to_string(label) + ".tum"), object);
  }
}

void WriteLabelFile(const Image16& instance, const fs::path& path,
                    const SyntheticEstimateOptions& o) {
  // A wrong label is static for a mover's feature, and the first visible mover's label for a
  // static one, so corruption makes no labels of its own.
  int first_mover = 0;
  for (uint16_t id : instance.pixels) {
    if (id != 0 && (first_mover == 0 || id < first_mover)) first_mover = id;
  }
  std::vector<LabelledFeature> features;
  for (int y = o.grid_px / 2; y < instance.height; y += o.grid_px) {
    for (int x = o.grid_px / 2; x < instance.width; x += o.grid_px) {
      const int id = instance.at(x, y);
      int label = id == 0 ? 0 : id + o.label_offset;
      if (o.corrupt_every > 0 && features.size() % o.corrupt_every == 0) {
        label = label != 0 ? 0 : (first_mover != 0 ? first_mover + o.label_offset : 0);
      }
      features.push_back({x + 0.5, y + 0.5, label});
    }
  }
  WriteLabels(path, features);
}

}  // namespace

std::string SyntheticEstimateOptions::Check() const {
  if (!std::isfinite(robot_offset_m) || !std::isfinite(robot_yaw_drift_deg_s) ||
      !std::isfinite(object_offset_m) || !std::isfinite(body_rotation_rad)) {
    return "offsets, drift and body rotation must be finite";
  }
  if (label_offset < 0) return "label_offset must be >= 0";
  if (grid_px < 1) return "grid_px must be >= 1";
  if (corrupt_every < 0) return "corrupt_every must be >= 0 (0 = none)";
  if (max_frames < -1) return "max_frames must be >= 0, or -1 for all";
  return "";
}

void WriteSyntheticEstimate(const fs::path& dataset, const fs::path& out,
                            const SyntheticEstimateOptions& o) {
  CheckOptions(o, "synthetic estimate options");
  fs::remove_all(out);
  fs::create_directories(out / "labels");
  fs::create_directories(out / "objects");
  WriteRobot(dataset, out, o);
  WriteObjects(dataset, out, o);
  for (int f = 0; o.max_frames < 0 || f < o.max_frames; ++f) {
    const fs::path instance = dataset / "gt" / "instance_0" / FrameFileName(f, ".png");
    if (!fs::exists(instance)) break;
    WriteLabelFile(ReadPng16(instance), LabelPath(out, f), o);
  }
}

}  // namespace mmvo::testing
