#include "sim/dataset/render_bench.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "mmvo/io/check_options.h"
#include "sim/source/frame_source.h"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Timing {
  double fps = 0;
  double mrays = 0;
};

Timing TimeRenderer(const Scenario& scenario, int samples_per_axis, const RenderBenchOptions& o) {
  Scenario s = scenario;
  s.camera.supersampling = samples_per_axis;
  FrameSource source(s, true);
  source.Render(o.first_frame);  // warm caches and first-touch allocations
  const uint64_t rays0 = source.rays_cast();
  const auto start = Clock::now();
  for (int i = 0; i < o.frames; ++i) source.Render(o.first_frame + i);
  const double elapsed = Seconds(start, Clock::now());
  return {o.frames / elapsed, (source.rays_cast() - rays0) / elapsed * 1e-6};
}

double TimeRaw(const Scenario& scenario, const RenderBenchOptions& o) {
  FrameSource source(scenario, true);
  source.renderer()->CastRawStereo(source.State(o.first_frame));  // warm-up
  uint64_t rays = 0;
  const auto start = Clock::now();
  for (int i = 0; i < o.frames; ++i) {
    rays += source.renderer()->CastRawStereo(source.State(o.first_frame + i));
  }
  return rays / Seconds(start, Clock::now()) * 1e-6;
}

// Lidar scans/s, one thread (a scan is 1081 single rays, cast in order): the poses of every
// beam, the mover update and the casts.
double TimeLidar(const Scenario& scenario, const RenderBenchOptions& o, int scans) {
  FrameSource source(scenario, true);
  const int first = int(o.first_frame / scenario.camera.fps * scenario.lidar.rate_hz);
  source.Scan(first);  // warm-up
  const auto start = Clock::now();
  for (int k = 0; k < scans; ++k) source.Scan(first + k);
  return scans / Seconds(start, Clock::now());
}

}  // namespace

std::string RenderBenchOptions::Check() const {
  if (frames < 1) return "frames must be >= 1, got " + std::to_string(frames);
  if (first_frame < 0) return "first_frame must be >= 0, got " + std::to_string(first_frame);
  if (threads < 1) return "threads must be >= 1, got " + std::to_string(threads);
  return "";
}

RenderBenchResult BenchRender(const Scenario& scenario, const RenderBenchOptions& options) {
  mmvo::CheckOptions(options, "bench render options");
  RenderBenchResult r;
  r.width = scenario.camera.width;
  r.height = scenario.camera.height;
  r.threads = options.threads;
  r.frames = options.frames;
  r.lidar_beams = scenario.lidar.beams;
  tbb::task_arena arena(options.threads);
  arena.execute([&] {
    r.raw_embree_mrays_per_s = TimeRaw(scenario, options);
    const Timing one = TimeRenderer(scenario, 1, options);
    const Timing four = TimeRenderer(scenario, 2, options);
    r.stereo_fps_1spp = one.fps;
    r.mrays_per_s_1spp = one.mrays;
    r.stereo_fps_4spp = four.fps;
    r.mrays_per_s_4spp = four.mrays;
  });
  r.lidar_scans = 4 * options.frames;
  r.lidar_scans_per_s = TimeLidar(scenario, options, r.lidar_scans);
  r.ratio = r.mrays_per_s_1spp / r.raw_embree_mrays_per_s;
  r.ratio_4spp = r.mrays_per_s_4spp / r.raw_embree_mrays_per_s;
  return r;
}

std::string RenderBenchResult::Table() const {
  char buffer[1024];
  std::snprintf(buffer, sizeof(buffer),
                "render benchmark: %dx%d stereo, %d threads, %d frames per configuration\n"
                "  %-28s %10s %12s\n"
                "  %-28s %10.1f %12.2f\n"
                "  %-28s %10.1f %12.2f\n"
                "  %-28s %10s %12.2f\n"
                "  ratio to raw Embree: %.3f at 1 spp, %.3f at 4 spp (target >= 0.5)\n"
                "  lidar: %.0f scans/s on one thread (%d beams, %d scans; the sensor makes 40)\n",
                width, height, threads, frames, "configuration", "stereo fps", "Mrays/s",
                "renderer, 1 spp", stereo_fps_1spp, mrays_per_s_1spp, "renderer, 4 spp (2x2)",
                stereo_fps_4spp, mrays_per_s_4spp, "raw Embree coherent cast", "-",
                raw_embree_mrays_per_s, ratio, ratio_4spp, lidar_scans_per_s, lidar_beams,
                lidar_scans);
  return buffer;
}

std::string RenderBenchResult::Json() const {
  nlohmann::json j;
  j["width"] = width;
  j["height"] = height;
  j["threads"] = threads;
  j["frames"] = frames;
  j["stereo_fps_1spp"] = stereo_fps_1spp;
  j["stereo_fps_4spp"] = stereo_fps_4spp;
  j["mrays_per_s_1spp"] = mrays_per_s_1spp;
  j["mrays_per_s_4spp"] = mrays_per_s_4spp;
  j["raw_embree_mrays_per_s"] = raw_embree_mrays_per_s;
  j["ratio"] = ratio;
  j["ratio_4spp"] = ratio_4spp;
  j["lidar_scans_per_s"] = lidar_scans_per_s;
  return j.dump(2) + "\n";
}

}  // namespace sim
