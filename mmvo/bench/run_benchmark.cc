#include "mmvo/bench/run_benchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>

#include "mmvo/pipeline/sequence_run.h"

namespace mmvo {
namespace {

double PeakRssMb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return double(usage.ru_maxrss) / 1024;  // Linux gives KiB
}

}  // namespace

nlohmann::json RunBenchmark::Json() const {
  nlohmann::json json;
  json["frames"] = frames;
  json["fps"] = fps;
  json["fps_with_reading"] = fps_with_reading;
  for (const auto& [stage, ms] : ms_per_stage) json["ms_per_stage"][stage] = ms;
  json["objects_tracked"] = objects_tracked;
  json["ms_per_object_frame"] = ms_per_object_frame;
  json["peak_rss_mb"] = peak_rss_mb;
  json["frame_ms"] = frame_ms;
  json["frame_objects"] = frame_objects;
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
  text += line;
  std::snprintf(line, sizeof(line),
                "%d objects tracked, %.2f ms per object and frame; peak memory %.0f MiB\n",
                objects_tracked, ms_per_object_frame, peak_rss_mb);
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
  result.objects_tracked = int(summary.objects.size());
  double object_ms = 0;
  long object_frames = 0;
  for (const auto& [label, object] : summary.objects) {
    object_ms += object.stats.ms;
    object_frames += object.stats.tracked + object.stats.gaps;
  }
  result.ms_per_object_frame = object_frames > 0 ? object_ms / double(object_frames) : 0;
  result.peak_rss_mb = PeakRssMb();
  result.frame_ms = summary.times.frame_ms;
  result.frame_objects = summary.times.frame_objects;
  return result;
}

}  // namespace mmvo
