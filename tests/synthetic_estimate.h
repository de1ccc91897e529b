// An estimate folder made from a dataset's ground truth with known perturbations, to test and
// demonstrate `mmvo eval` before the pipeline exists (and to check it against known answers).
#pragma once

#include <filesystem>
#include <string>

namespace mmvo::testing {

struct SyntheticEstimateOptions {
  double robot_offset_m = 0.1;       // added along world x to every robot pose after the first
  double robot_yaw_drift_deg_s = 0;  // heading drift about the first pose [deg/s]
  int label_offset = 8;              // mover id k is reported as label k + label_offset
  double object_offset_m = 0.0;      // added along world x to every object pose [m]
  double body_rotation_rad = 0.9;    // constant rotation of the estimated object axes [rad]
  int grid_px = 8;                   // features on a grid of this spacing [px]
  int corrupt_every = 20;            // every n-th feature gets a wrong label (0 = none)
  int max_frames = -1;               // label files for at most this many frames (-1 = all)
  std::string Check() const;         // empty when valid
};

// Writes OUT/cam0.tum, OUT/objects/<label>.tum and OUT/labels/%06d.txt for the dataset. Throws
// std::invalid_argument for options that Check() rejects.
void WriteSyntheticEstimate(const std::filesystem::path& dataset, const std::filesystem::path& out,
                            const SyntheticEstimateOptions& options = {});

}  // namespace mmvo::testing
