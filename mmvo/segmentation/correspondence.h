// The input and output of motion segmentation: 3D-3D correspondences of points triangulated
// in two key frames (from = earlier, to = later, each in its camera frame), with a position
// uncertainty per point, and the segmentation found: rigid motions and a label per point.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "mmvo/geometry/pose.h"

namespace mmvo {

struct Correspondence {
  Vec3 from;            // point in the first key frame [m]
  Vec3 to;              // the same point in the second key frame [m]
  double sigma = 0.01;  // standard deviation of the position difference, per axis [m]
};

struct Segmentation {
  static constexpr int kOutlier = -1;
  std::vector<int> labels;     // per correspondence: index into motions, or kOutlier
  std::vector<Pose3> motions;  // to_from_from of each motion: to = motion * from
};

// Rigid motion (no scale) that best maps from onto to in the least-squares sense (Kabsch /
// Umeyama via Eigen). Needs at least 3 non-collinear points; returns false otherwise.
bool FitRigidMotion(std::span<const Correspondence> correspondences, std::span<const int> indices,
                    Pose3* to_from_from);

// Squared residual of a correspondence under a motion, in units of its sigma (chi-square
// with 3 degrees of freedom for an inlier).
double NormalisedResidual2(const Correspondence& c, const Pose3& to_from_from);

// `x y z x' y' z' [sigma]` per line, `#` comments and blank lines allowed. Throws InputError
// naming the file and line for anything else (or for sigma <= 0).
std::vector<Correspondence> ReadCorrespondences(const std::filesystem::path& path);

}  // namespace mmvo
