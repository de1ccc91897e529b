// Writes the lidar scans of a dataset (docs/formats.md): lidar/scan.yaml (the ROS LaserScan
// header fields), lidar/times.txt and lidar/ranges.txt (one scan per line); the ground truth
// under gt/: gt/lidar/instance.txt (per-beam instance ids, one scan per line) and
// gt/lidar/world_from_lidar.tum (the lidar's pose at each scan's first beam).
#pragma once

#include <filesystem>
#include <fstream>

#include "mmvo/io/trajectory.h"
#include "sim/render/lidar.h"

namespace sim {

class LidarWriter {
 public:
  // Creates the folders under `root` (a dataset's staging folder) and writes lidar/scan.yaml.
  LidarWriter(const std::filesystem::path& root, const LidarModel& model,
              const Pose3& base_from_lidar);
  void Add(const LidarScan& scan, const Pose3& world_from_lidar_first_beam);
  // Flushes and writes the pose file; throws if a write failed.
  void Finish();
  int scans() const { return int(poses_.size()); }

 private:
  std::filesystem::path root_;
  std::ofstream times_, ranges_, instance_;
  mmvo::Trajectory poses_;
};

}  // namespace sim
