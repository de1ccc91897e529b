// `mmvo bench render`: stereo frames/s and primary Mrays/s of the full renderer at 1 and 4
// samples per pixel, beside a raw Embree coherent-ray cast of the same scene and view, all in
// one run. The ratio (renderer Mrays/s over raw Embree Mrays/s) is the figure, at 1 spp and at
// the default 2x2 supersampling (where per-pixel shading amortises over the samples). Also
// the lidar's scans/s on one thread.
#pragma once

#include <string>

#include "sim/scenario/scenario.h"

namespace sim {

struct RenderBenchOptions {
  int frames = 30;      // frames rendered per configuration
  int first_frame = 0;  // frame index to start at
  int threads = 2;      // worker threads

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct RenderBenchResult {
  int width = 0, height = 0, threads = 0, frames = 0;
  double stereo_fps_1spp = 0;
  double stereo_fps_4spp = 0;
  double mrays_per_s_1spp = 0;
  double mrays_per_s_4spp = 0;
  double raw_embree_mrays_per_s = 0;
  double ratio = 0;       // mrays_per_s_1spp / raw_embree_mrays_per_s
  double ratio_4spp = 0;  // mrays_per_s_4spp / raw_embree_mrays_per_s (the default camera)
  int lidar_beams = 0, lidar_scans = 0;  // per scan; scans timed (4 per frame)
  double lidar_scans_per_s = 0;          // one thread [1/s]

  std::string Table() const;
  std::string Json() const;
};

RenderBenchResult BenchRender(const Scenario& scenario, const RenderBenchOptions& options);

}  // namespace sim
