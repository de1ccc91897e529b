#include "sim/dataset/simulate.h"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <cmath>
#include <thread>

#include "mmvo/io/atomic_dir.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/frame_files.h"
#include "sim/dataset/dataset_writer.h"
#include "sim/dataset/lidar_writer.h"
#include "sim/dataset/occupancy_map.h"
#include "sim/dataset/overview.h"
#include "sim/source/frame_source.h"

namespace sim {

namespace fs = std::filesystem;

int FrameCount(const Scenario& scenario) {
  return std::max(1, int(std::ceil(scenario.duration_s * scenario.camera.fps - 1e-9)));
}

namespace {

void WriteFrameImages(const fs::path& root, int index, const StereoFrame& frame) {
  const std::string name = mmvo::FrameFileName(index, ".png");
  // Four independent files: compress them in parallel.
  tbb::task_group group;
  group.run([&] { mmvo::WritePng(root / "image_0" / name, frame.left); });
  group.run([&] { mmvo::WritePng(root / "image_1" / name, frame.right); });
  group.run([&] { mmvo::WritePng(root / "gt" / "instance_0" / name, frame.instance); });
  group.run([&] { mmvo::WritePng(root / "gt" / "depth_0" / name, frame.depth_mm); });
  group.wait();
}

void MakeFolders(const fs::path& root, bool gt_only) {
  fs::create_directories(root / "gt" / "objects");
  if (gt_only) return;
  for (const char* sub : {"image_0", "image_1", "gt/instance_0", "gt/depth_0"}) {
    fs::create_directories(root / sub);
  }
}

}  // namespace

std::string SimulateOptions::Check() const {
  if (threads < 0) return "threads must be >= 0 (0 = all cores), got " + std::to_string(threads);
  if (max_frames == 0 || max_frames < -1) {
    return "max_frames must be >= 1 or -1 (all), got " + std::to_string(max_frames);
  }
  return "";
}

SimulateSummary Simulate(const Scenario& scenario_in, const fs::path& output,
                         const SimulateOptions& options) {
  mmvo::CheckOptions(options, "simulate options");
  Scenario scenario = scenario_in;
  if (options.seed) scenario.seed = *options.seed;
  const int threads = options.threads > 0 ? options.threads
                                          : int(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(threads);
  SimulateSummary summary;
  arena.execute([&] {
    FrameSource source(scenario, /*render=*/!options.gt_only);  // validates the geometry
    const int total = options.max_frames >= 0 ? std::min(options.max_frames, FrameCount(scenario))
                                              : FrameCount(scenario);
    mmvo::AtomicDirectory dir(output);
    MakeFolders(dir.staging(), options.gt_only);
    DatasetTrajectories trajectories;
    trajectories.world_from_objects.resize(scenario.movers.size());
    for (int i = 0; i < total; ++i) {
      const FrameTruth truth = source.Truth(i);
      trajectories.times_s.push_back(truth.time_s);
      trajectories.world_from_cam0.push_back({truth.time_s, truth.world_from_cam0});
      trajectories.world_from_base.push_back({truth.time_s, truth.world_from_base});
      for (size_t k = 0; k < scenario.movers.size(); ++k) {
        trajectories.world_from_objects[k].push_back({truth.time_s, truth.world_from_objects[k]});
      }
      if (!options.gt_only) WriteFrameImages(dir.staging(), i, source.Render(i));
      if (options.progress) options.progress(i + 1, total);
    }
    if (!options.gt_only && scenario.lidar.enabled) {
      // Scans over the frames' time span: those starting before the last frame's period ends.
      LidarWriter lidar(dir.staging(), scenario.lidar, source.base_from_lidar());
      const double end_s = total / scenario.camera.fps;
      for (int k = 0; source.ScanTime(k) < end_s - 1e-9; ++k) {
        const LidarScan scan = source.Scan(k);
        lidar.Add(scan, source.robot().PoseAt(scan.time_s) * source.base_from_lidar());
      }
      lidar.Finish();
      summary.lidar_scans = lidar.scans();
    }
    trajectories.path_length_m = source.robot().DistanceAt(trajectories.times_s.back());
    WriteOccupancyMap(dir.staging() / "map", RasteriseFloor(source.world().outline));
    if (options.overview) {
      mmvo::WritePng(dir.staging() / "overview.png", RenderOverview(scenario, source));
    }
    WriteDatasetFiles(dir.staging(), scenario, source.rig(), source.base_from_cam0(), trajectories,
                      options.gt_only);
    dir.Commit();
    summary.frames = total;
    summary.duration_s = trajectories.times_s.back();
    summary.path_length_m = trajectories.path_length_m;
    summary.rays_cast = source.rays_cast();
  });
  return summary;
}

}  // namespace sim
