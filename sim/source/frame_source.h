// The simulated world over time: the robot, the movers, and (optionally) the renderer; gives
// each frame's exact poses and rendered images. Used by the dataset writer, the benchmarks and
// tests, so all of them see the same frames.
#pragma once

#include <memory>

#include "mmvo/geometry/camera.h"
#include "sim/motion/motion.h"
#include "sim/render/lidar.h"
#include "sim/render/stereo_renderer.h"
#include "sim/scenario/scenario.h"
#include "sim/world/world.h"

namespace sim {

struct FrameTruth {
  int index = 0;
  double time_s = 0;
  Pose3 world_from_base;
  Pose3 world_from_cam0;
  std::vector<Pose3> world_from_objects;  // scenario mover order
};

class FrameSource {
 public:
  // Builds the world and the motions and checks the scenario's geometry (throws ScenarioError).
  FrameSource(const Scenario& scenario, bool render);
  ~FrameSource();

  double FrameTime(int index) const;
  FrameTruth Truth(int index) const;
  // Poses at shutter open, frame time and shutter close.
  FrameState State(int index) const;
  StereoFrame Render(int index);

  // Lidar scans: one every 1 / rate_hz from t = 0. Scan needs render = true and the lidar
  // enabled.
  double ScanTime(int scan) const;
  ScanState LidarState(int scan) const;
  LidarScan Scan(int scan);
  const Pose3& base_from_lidar() const { return base_from_lidar_; }

  const World& world() const { return *world_; }
  const RobotMotion& robot() const { return *robot_; }
  const Pose3& base_from_cam0() const { return base_from_cam0_; }
  mmvo::StereoRig rig() const;
  StereoRenderer* renderer() { return renderer_.get(); }
  uint64_t rays_cast() const { return renderer_ ? renderer_->rays_cast() : 0; }
  uint64_t lidar_rays_cast() const { return lidar_ ? lidar_->rays_cast() : 0; }

 private:
  Scenario scenario_;
  std::unique_ptr<World> world_;
  std::unique_ptr<RobotMotion> robot_;
  std::vector<std::unique_ptr<Motion>> movers_;
  Pose3 base_from_cam0_;
  Pose3 base_from_lidar_;
  std::unique_ptr<StereoRenderer> renderer_;
  std::unique_ptr<LidarRenderer> lidar_;
};

// base_from_cam0 of the scenario's camera mounting.
Pose3 BaseFromCam0(const CameraModel& camera);

}  // namespace sim
