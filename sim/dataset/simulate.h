// `mmvo simulate`: scenario -> dataset folder (docs/formats.md), written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "sim/scenario/scenario.h"

namespace sim {

struct SimulateOptions {
  int max_frames = -1;           // render at most this many frames (< 0 = the whole scenario)
  int threads = 0;               // worker threads (0 = all cores); output does not depend on it
  std::optional<uint64_t> seed;  // overrides the scenario's seed (noise, jitter)
  bool gt_only = false;          // poses and metadata only, no images or lidar scans
  bool overview = false;         // also write overview.png (sim/dataset/overview.h)
  // Called after each frame with (frames done, frames in all); may be empty.
  std::function<void(int, int)> progress;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct SimulateSummary {
  int frames = 0;
  double duration_s = 0;     // time span of the frames written [s]
  double path_length_m = 0;  // distance the robot base travelled over them [m]
  uint64_t rays_cast = 0;
  int lidar_scans = 0;  // scans written under lidar/ (0 without the lidar or with gt_only)
};

// Number of frames of a scenario: one every 1/fps from t = 0 while t < duration_s.
int FrameCount(const Scenario& scenario);

// Builds the world, checks the scenario's geometry (ScenarioError on failure, nothing written),
// renders every frame and writes the dataset to `output`; a failure leaves nothing under that
// name (a previous dataset there is replaced only on success).
SimulateSummary Simulate(const Scenario& scenario, const std::filesystem::path& output,
                         const SimulateOptions& options);

}  // namespace sim
