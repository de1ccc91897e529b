// The estimate folder (docs/formats.md), as `mmvo run` writes it and `mmvo eval` reads it:
// cam0.tum (world_from_cam0), objects/<label>.tum (world_from_object per motion label) and
// labels/%06d.txt (one feature per line: `u v label`, 0 = static; `#` comments allowed).
#pragma once

#include <filesystem>
#include <map>
#include <vector>

#include "mmvo/io/trajectory.h"

namespace mmvo {

struct LabelledFeature {
  double u = 0, v = 0;  // pixel coordinates (pixel (i, j) covers [i, i+1) x [j, j+1))
  int label = 0;        // 0 = static scene, k > 0 = motion k, kNoLabel = not labelled
  static constexpr int kNoLabel = -1;
};

// Throws InputError naming the file and line for a line that is not `u v label` with an
// integer label >= -1.
std::vector<LabelledFeature> ReadLabels(const std::filesystem::path& path);
void WriteLabels(const std::filesystem::path& path, const std::vector<LabelledFeature>& features);

// Path of the label file of a frame: labels/%06d.txt.
std::filesystem::path LabelPath(const std::filesystem::path& estimate, int frame);

struct EstimateFolder {
  Trajectory cam0;                    // empty when the folder has no cam0.tum
  std::map<int, Trajectory> objects;  // by label
};

// Reads cam0.tum and objects/*.tum (labels are read per frame with ReadLabels); `objects`, when
// given, is another folder of object trajectories inside the estimate (e.g.
// object_variants/surface_centroid_online). Throws InputError for a missing folder, a
// malformed file, or an object file not named <label>.tum.
EstimateFolder ReadEstimateFolder(const std::filesystem::path& estimate,
                                  const std::filesystem::path& objects = "objects");

}  // namespace mmvo
