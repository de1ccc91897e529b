// A KITTI-odometry style stereo folder as the pipeline sees it: image_0/ and image_1/
// (%06d.png, 8-bit grey, rectified), calib.txt (P0, P1), times.txt, and start_pose.tum when
// the folder offers one (world_from_cam0 at frame 0). Nothing else is read: no ground truth.
// The images may also come from elsewhere (StereoImages): `mmvo check` streams the renderer's
// frames into the pipeline and the folder then holds the metadata only.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "mmvo/io/image.h"
#include "mmvo/io/trajectory.h"

namespace mmvo {

// Where a run's images come from, frame by frame, in increasing order.
class StereoImages {
 public:
  virtual ~StereoImages() = default;
  // Both images of `frame`, of the sequence's size; throws for a frame it cannot give.
  virtual void Load(int frame, Image8* left, Image8* right) = 0;
};

struct ImageSize {
  int width = 0, height = 0;  // [px]
};

class StereoSequence {
 public:
  // Throws InputError naming the file (and line) for a missing or malformed part.
  explicit StereoSequence(std::filesystem::path folder);
  // The metadata only (calib.txt, times.txt, start_pose.tum), for images of `size` that come
  // from a StereoImages; Load then reads whatever PNGs the folder has.
  StereoSequence(std::filesystem::path folder, ImageSize size);
  int size() const { return int(times_.size()); }
  const StereoRig& rig() const { return rig_; }
  double time_s(int frame) const { return times_.at(frame); }
  // world_from_cam0 at frame 0, when start_pose.tum exists; else the estimate stays in the
  // frame of the first camera.
  const std::optional<Pose3>& start_pose() const { return start_pose_; }
  // Reads both images of a frame; throws InputError if either is missing or of another size.
  void Load(int frame, Image8* left, Image8* right) const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void ReadMetadata(ImageSize size);

  std::filesystem::path folder_;
  StereoRig rig_;
  std::vector<double> times_;
  std::optional<Pose3> start_pose_;
};

}  // namespace mmvo
