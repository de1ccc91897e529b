// The small text files of a dataset folder: calibration, times, trajectories, object list,
// ORB-SLAM2 settings and metadata.
#pragma once

#include <filesystem>
#include <vector>

#include "mmvo/geometry/camera.h"
#include "mmvo/io/trajectory.h"
#include "sim/scenario/scenario.h"

namespace sim {

struct DatasetTrajectories {
  std::vector<double> times_s;
  mmvo::Trajectory world_from_cam0;
  mmvo::Trajectory world_from_base;
  std::vector<mmvo::Trajectory> world_from_objects;  // per mover, scenario order
  double path_length_m = 0;  // distance the robot base travelled by the last frame [m]
};

// Writes calib.txt, times.txt, poses.txt, start_pose.tum, gt/cam0.tum, gt/base.tum,
// gt/objects/<id>.tum, gt/objects.yaml, scenario.yaml, orbslam2.yaml and meta.json.
void WriteDatasetFiles(const std::filesystem::path& root, const Scenario& scenario,
                       const mmvo::StereoRig& rig, const Pose3& base_from_cam0,
                       const DatasetTrajectories& trajectories, bool gt_only);

}  // namespace sim
