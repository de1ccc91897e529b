#include "mmvo/bench/run_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>

#include "mmvo/pipeline/sequence_run.h"

namespace mmvo {

nlohmann::json RunBenchmark::Json() const {
  nlohmann::json json;
  json["frames"] = frames;
  json["fps"] = fps;
  json["fps_with_reading"] = fps_with_reading;
  for (const auto& [stage, ms] : ms_per_stage) json["ms_per_stage"][stage] = ms;
  return json;
}

std::string RunBenchmark::Table() const {
  std::string text;
  char line[160];
  std::snprintf(line, sizeof(line), "%-10s %8s\n", "stage", "ms/frame");
  text += line;
  for (const auto& [stage, ms] : ms_per_stage) {
    std::snprintf(line, sizeof(line), "%-10s %8.2f\n", stage.c_str(), ms);
    text += line;
  }
  std::snprintf(line, sizeof(line),
                "%d frames, one thread: %.1f frames/s (%.1f with PNG reading)\n", frames, fps,
                fps_with_reading);
  return text + line;
}

RunBenchmark BenchmarkRun(const StereoSequence& sequence, const RunOptions& options, RunMode mode,
                          int max_frames) {
  cv::setNumThreads(1);  // one core: the real-time target
  RunRequest request;
  request.mode = mode;
  request.max_frames = max_frames;
  request.write = false;
  const RunSummary summary = RunSequence(sequence, "", options, request);
  const double frames = std::max(1, summary.frames);
  RunBenchmark result;
  result.frames = summary.frames;
  result.fps = 1000.0 * frames / summary.times.ProcessingMs();
  const auto read = summary.times.total_ms.find("read");
  const double read_ms = read == summary.times.total_ms.end() ? 0.0 : read->second;
  result.fps_with_reading = 1000.0 * frames / (summary.times.ProcessingMs() + read_ms);
  for (const auto& [stage, ms] : summary.times.total_ms) result.ms_per_stage[stage] = ms / frames;
  return result;
}

}  // namespace mmvo
