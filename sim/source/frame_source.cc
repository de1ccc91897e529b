#include "sim/source/frame_source.h"

#include <stdexcept>

#include "sim/physics/collision_check.h"
#include "sim/physics/physics_movers.h"
#include "sim/world/validate.h"

namespace sim {

Pose3 BaseFromCam0(const CameraModel& camera) {
  return mmvo::MakePose(mmvo::BaseFromOpticalRotation(camera.mount_pitch_rad),
                        Vec3(camera.mount_forward_m, 0.0, camera.mount_height_m));
}

FrameSource::FrameSource(const Scenario& scenario, bool render)
    : scenario_(scenario),
      world_(std::make_unique<World>(BuildWorld(scenario, /*textures=*/render))),
      robot_(std::make_unique<RobotMotion>(scenario.robot, scenario.duration_s)),
      base_from_cam0_(BaseFromCam0(scenario.camera)),
      base_from_lidar_(BaseFromLidar(scenario.lidar)) {
  movers_ = MakeAllMoverMotions(scenario_, *world_, *robot_);
  std::vector<const Motion*> motions;
  for (const auto& m : movers_) motions.push_back(m.get());
  std::vector<int> ids;
  for (const Mover& mover : scenario_.movers) ids.push_back(mover.id);
  CheckScenarioGeometry(scenario_, world_->outline, *robot_, motions);
  CheckCollisions(scenario_, *world_, *robot_, motions);
  if (render) {
    renderer_ = std::make_unique<StereoRenderer>(*world_, scenario_.camera, ids, scenario_.seed);
    if (scenario_.lidar.enabled) {  // its own Embree device and BVH: only when it is used
      lidar_ = std::make_unique<LidarRenderer>(*world_, scenario_.lidar, ids, scenario_.seed);
    }
  }
}

FrameSource::~FrameSource() = default;

double FrameSource::FrameTime(int index) const { return index / scenario_.camera.fps; }

FrameTruth FrameSource::Truth(int index) const {
  FrameTruth truth;
  truth.index = index;
  truth.time_s = FrameTime(index);
  truth.world_from_base = robot_->PoseAt(truth.time_s);
  truth.world_from_cam0 = truth.world_from_base * base_from_cam0_;
  for (const auto& motion : movers_)
    truth.world_from_objects.push_back(motion->PoseAt(truth.time_s));
  return truth;
}

FrameState FrameSource::State(int index) const {
  FrameState state;
  state.index = index;
  const double t = FrameTime(index), half = scenario_.camera.exposure_s / 2;
  const double times[3] = {t - half, t, t + half};
  for (int s = 0; s < 3; ++s) {
    state.world_from_cam0[s] = robot_->PoseAt(times[s]) * base_from_cam0_;
    for (const auto& motion : movers_)
      state.world_from_objects[s].push_back(motion->PoseAt(times[s]));
  }
  return state;
}

StereoFrame FrameSource::Render(int index) { return renderer_->Render(State(index)); }

double FrameSource::ScanTime(int scan) const { return scan / scenario_.lidar.rate_hz; }

ScanState FrameSource::LidarState(int scan) const {
  const LidarModel& lidar = scenario_.lidar;
  ScanState state;
  state.index = scan;
  state.time_s = ScanTime(scan);
  const double dt = lidar.TimeIncrement();
  for (int i = 0; i < lidar.beams; ++i) {
    state.world_from_lidar.push_back(robot_->PoseAt(state.time_s + i * dt) * base_from_lidar_);
  }
  const double times[3] = {state.time_s, state.time_s + (lidar.beams - 1) * dt / 2,
                           state.time_s + (lidar.beams - 1) * dt};
  for (int s = 0; s < 3; ++s) {
    for (const auto& motion : movers_)
      state.world_from_objects[s].push_back(motion->PoseAt(times[s]));
  }
  return state;
}

LidarScan FrameSource::Scan(int scan) {
  if (!lidar_) {
    throw std::logic_error(
        "FrameSource::Scan needs render = true and the scenario's lidar enabled");
  }
  return lidar_->Scan(LidarState(scan));
}

mmvo::StereoRig FrameSource::rig() const {
  mmvo::StereoRig rig;
  const CameraModel& c = scenario_.camera;
  rig.left = mmvo::PinholeCamera{c.width, c.height, c.fx, c.fy, c.cx, c.cy};
  rig.baseline_m = c.baseline_m;
  return rig;
}

}  // namespace sim
