#include "mmvo/pipeline/stereo_sequence.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mmvo/io/frame_files.h"
#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

// Datasets of mmvo simulate before format_version 2 wrote calib.txt's principal point in the
// continuous pixel convention, half a pixel off for this reader: refuse them rather than run
// half a pixel off. Folders without meta.json (KITTI and other tools) are taken as they are.
void RefuseOldMmvoCalibration(const std::filesystem::path& folder) {
  const std::filesystem::path meta = folder / "meta.json";
  if (!std::filesystem::exists(meta)) return;
  std::ifstream in(meta);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object() || json.value("format", "") != "mmvo-dataset") return;
  const nlohmann::json version = json.value("format_version", nlohmann::json());
  if (version.is_number_integer() && version.get<int>() < 2) {
    throw InputError(meta.string() + ": format_version " + version.dump() +
                     " writes calib.txt with pixel centres at +0.5, half a pixel off the "
                     "OpenCV convention it is read in; simulate the dataset again");
  }
}

std::filesystem::path ImagePath(const std::filesystem::path& folder, int camera, int frame) {
  return folder / ("image_" + std::to_string(camera)) / FrameFileName(frame, ".png");
}

}  // namespace

StereoSequence::StereoSequence(std::filesystem::path folder) : folder_(std::move(folder)) {
  if (!std::filesystem::is_directory(folder_)) {
    throw InputError(folder_.string() + ": not a folder");
  }
  const std::filesystem::path first = ImagePath(folder_, 0, 0);
  if (!std::filesystem::exists(first)) throw InputError(first.string() + ": missing");
  const Image8 image = ReadPng8(first);
  ReadMetadata({image.width, image.height});
  for (int frame : {0, size() - 1}) {
    for (int camera : {0, 1}) {
      if (!std::filesystem::exists(ImagePath(folder_, camera, frame))) {
        throw InputError(ImagePath(folder_, camera, frame).string() +
                         ": missing (times.txt lists " + std::to_string(size()) + " frames)");
      }
    }
  }
}

StereoSequence::StereoSequence(std::filesystem::path folder, ImageSize size)
    : folder_(std::move(folder)) {
  if (!std::filesystem::is_directory(folder_)) {
    throw InputError(folder_.string() + ": not a folder");
  }
  if (size.width <= 0 || size.height <= 0) {
    throw std::invalid_argument("StereoSequence: image size must be positive, got " +
                                std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  ReadMetadata(size);
}

void StereoSequence::ReadMetadata(ImageSize size) {
  RefuseOldMmvoCalibration(folder_);
  times_ = ReadTimes(folder_ / "times.txt");
  if (times_.empty()) throw InputError((folder_ / "times.txt").string() + ": no frames");
  rig_ = ReadKittiCalib(folder_ / "calib.txt", size.width, size.height);
  if (std::string e = rig_.left.Check(); !e.empty()) {
    throw InputError((folder_ / "calib.txt").string() + ": P0: " + e);
  }
  if (!(rig_.baseline_m > 0)) {
    throw InputError((folder_ / "calib.txt").string() +
                     ": P1[0][3] must be -fx * baseline with a baseline > 0 (right camera at +x)");
  }
  const std::filesystem::path start = folder_ / "start_pose.tum";
  if (std::filesystem::exists(start)) {
    const Trajectory poses = ReadTum(start);
    if (poses.size() != 1) throw InputError(start.string() + ": expected exactly one pose");
    start_pose_ = poses.front().pose;
  }
}

void StereoSequence::Load(int frame, Image8* left, Image8* right) const {
  *left = ReadPng8(ImagePath(folder_, 0, frame));
  *right = ReadPng8(ImagePath(folder_, 1, frame));
  for (const auto& [image, camera] : {std::pair{left, 0}, std::pair{right, 1}}) {
    if (image->width != rig_.left.width || image->height != rig_.left.height) {
      throw InputError(ImagePath(folder_, camera, frame).string() + ": " +
                       std::to_string(image->width) + "x" + std::to_string(image->height) +
                       " image, expected " + std::to_string(rig_.left.width) + "x" +
                       std::to_string(rig_.left.height) + " as frame 0");
    }
  }
}

}  // namespace mmvo
