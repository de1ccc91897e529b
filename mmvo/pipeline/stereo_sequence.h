// A KITTI-odometry style stereo folder as the pipeline sees it: image_0/ and image_1/
// (%06d.png, 8-bit grey, rectified), calib.txt (P0, P1), times.txt, and start_pose.tum when
// the folder offers one (world_from_cam0 at frame 0). Nothing else is read: no ground truth.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "mmvo/io/image.h"
#include "mmvo/io/trajectory.h"

namespace mmvo {

class StereoSequence {
 public:
  // Throws InputError naming the file (and line) for a missing or malformed part.
  explicit StereoSequence(std::filesystem::path folder);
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
  std::filesystem::path folder_;
  StereoRig rig_;
  std::vector<double> times_;
  std::optional<Pose3> start_pose_;
};

}  // namespace mmvo
