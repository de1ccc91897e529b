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

// Seconds and primary rays of each configuration, summed over the frames.
struct Timing {
  double seconds = 0;
  uint64_t rays = 0;
  void Add(Clock::time_point start, uint64_t cast) {
    seconds += Seconds(start, Clock::now());
    rays += cast;
  }
};

// The raw cast, the renderer at 1 spp and at 4 spp take turns frame by frame, so that a change
// in the machine's speed during the run (other tenants, frequency) weighs on all three alike.
void TimeInterleaved(const Scenario& scenario, const RenderBenchOptions& o, Timing& raw,
                     Timing& one, Timing& four) {
  Scenario s1 = scenario, s4 = scenario;
  s1.camera.supersampling = 1;
  s4.camera.supersampling = 2;
  FrameSource source1(s1, true), source4(s4, true);
  // Warm caches and first-touch allocations.
  source1.renderer()->CastRawStereo(source1.State(o.first_frame));
  source1.Render(o.first_frame);
  source4.Render(o.first_frame);
  for (int i = 0; i < o.frames; ++i) {
    const int frame = o.first_frame + i;
    auto start = Clock::now();
    raw.Add(start, source1.renderer()->CastRawStereo(source1.State(frame)));
    const uint64_t rays1 = source1.rays_cast();
    start = Clock::now();
    source1.Render(frame);
    one.Add(start, source1.rays_cast() - rays1);
    const uint64_t rays4 = source4.rays_cast();
    start = Clock::now();
    source4.Render(frame);
    four.Add(start, source4.rays_cast() - rays4);
  }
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
  Timing raw, one, four;
  arena.execute([&] { TimeInterleaved(scenario, options, raw, one, four); });
  r.raw_embree_mrays_per_s = raw.rays / raw.seconds * 1e-6;
  r.stereo_fps_1spp = options.frames / one.seconds;
  r.mrays_per_s_1spp = one.rays / one.seconds * 1e-6;
  r.stereo_fps_4spp = options.frames / four.seconds;
  r.mrays_per_s_4spp = four.rays / four.seconds * 1e-6;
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
