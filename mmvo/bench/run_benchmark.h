// `mmvo bench run`: frames/s and ms per stage of the visual odometry on one thread. Frames/s
// counts the processing stages, not reading the PNG files (a camera delivers pixels);
// fps_with_reading counts both.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "mmvo/pipeline/run_options.h"
#include "mmvo/pipeline/sequence_run.h"
#include "mmvo/pipeline/stereo_sequence.h"

namespace mmvo {

struct RunBenchmark {
  int frames = 0;
  double fps = 0;                              // frames per second of processing [1/s]
  double fps_with_reading = 0;                 // the same with the PNG reading [1/s]
  std::map<std::string, double> ms_per_stage;  // per frame [ms], run.json's stage names
  nlohmann::json Json() const;  // frames, fps, fps_with_reading, ms_per_stage.<stage>
  std::string Table() const;    // stage and ms/frame, then the frames/s line
};

// Runs `mode` over the first `max_frames` frames (-1: all) without writing anything. Sets
// OpenCV to one thread for the process: the figure is that of one core.
RunBenchmark BenchmarkRun(const StereoSequence& sequence, const RunOptions& options, RunMode mode,
                          int max_frames);

}  // namespace mmvo
