// `mmvo bench run`: frames/s and ms per stage of the visual odometry on one thread. Frames/s
// counts the processing stages, not reading the PNG files (a camera delivers pixels);
// fps_with_reading counts both.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mmvo/pipeline/run_options.h"
#include "mmvo/pipeline/sequence_run.h"
#include "mmvo/pipeline/stereo_sequence.h"

namespace mmvo {

struct RunBenchmark {
  int frames = 0;
  double fps = 0;                              // frames per second of processing [1/s]
  double fps_with_reading = 0;                 // the same with the PNG reading [1/s]
  std::map<std::string, double> ms_per_stage;  // per frame [ms], run.json's stage names
  int objects_tracked = 0;         // motion labels given an odometry of their own (multi mode)
  double ms_per_object_frame = 0;  // their odometries' time over the frames they were tracked
                                   // in: the cost of one more body in view [ms]
  double peak_rss_mb = 0;          // the process's peak resident memory so far (getrusage; with
                                   // several runs in one process, the largest) [MiB]
  std::vector<double> frame_ms;    // per frame, the processing stages' time [ms]
  std::vector<int> frame_objects;  // per frame, the object labels live after it (multi mode)
  // frames, fps, fps_with_reading, ms_per_stage.<stage>, objects_tracked,
  // ms_per_object_frame, peak_rss_mb, frame_ms, frame_objects
  nlohmann::json Json() const;
  std::string Table() const;  // stage and ms/frame, then the frames/s line
};

// Runs `mode` over the first `max_frames` frames (-1: all) without writing anything. Sets
// OpenCV to one thread for the process: the figure is that of one core.
RunBenchmark BenchmarkRun(const StereoSequence& sequence, const RunOptions& options, RunMode mode,
                          int max_frames);

}  // namespace mmvo
