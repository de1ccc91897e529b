// Trajectory files: TUM (`t tx ty tz qx qy qz qw`, single spaces, seconds, no trailing
// delimiter, as evo reads them) and KITTI (3x4 row-major per line), plus KITTI calib/times.
#pragma once

#include <filesystem>
#include <vector>

#include "mmvo/geometry/camera.h"
#include "mmvo/geometry/pose.h"

namespace mmvo {

struct StampedPose {
  double time_s = 0;
  Pose3 pose = Pose3::Identity();
};
using Trajectory = std::vector<StampedPose>;

void WriteTum(const std::filesystem::path& path, const Trajectory& trajectory);
// Throws InputError naming the file and line when a line is not 8 numbers or a quaternion is
// not unit, or naming the file when it cannot be read.
Trajectory ReadTum(const std::filesystem::path& path);

void WriteKittiPoses(const std::filesystem::path& path, const std::vector<Pose3>& poses);
void WriteTimes(const std::filesystem::path& path, const std::vector<double>& times_s);
// KITTI calib.txt: P0 (left) and P1 (right) 3x4 with P1[0][3] = -fx * baseline, the
// principal point in the OpenCV/KITTI pixel convention (pixel centres at integers): the rig's
// continuous cx, cy minus kContinuousFromOpenCvPx.
void WriteKittiCalib(const std::filesystem::path& path, const StereoRig& rig);

// Readers of the same files; each throws InputError naming the file and line for a line of the
// wrong shape (KITTI poses: 12 numbers with an orthonormal rotation; times: one number, not
// decreasing; calib: `P0:` and `P1:` rows of 12 numbers, rectified: same intrinsics).
std::vector<Pose3> ReadKittiPoses(const std::filesystem::path& path);
std::vector<double> ReadTimes(const std::filesystem::path& path);
// image_width/height are not in calib.txt; the rig gets them from the caller. The principal
// point is read in the OpenCV/KITTI convention and returned in mmvo's continuous one.
StereoRig ReadKittiCalib(const std::filesystem::path& path, int image_width, int image_height);

}  // namespace mmvo
