#include "sim/render/lidar.h"

#include <cmath>
#include <stdexcept>

#include "sim/render/random.h"

namespace sim {
namespace {

// Standard normal from two keyed uniforms (Box-Muller).
double KeyedGaussian(uint64_t seed, int scan, int beam) {
  const uint64_t key =
      HashKey(seed, uint64_t(RandomPurpose::kLidarNoise), uint64_t(scan), uint64_t(beam));
  const double u1 = (double(key >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = double(Mix64(key) >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

Pose3 BaseFromLidar(const LidarModel& lidar) {
  return Pose3(Eigen::Translation3d(lidar.mount_forward_m, 0, lidar.mount_height_m));
}

double LidarSigma(const LidarModel& lidar, double range_m) {
  return range_m <= lidar.split_m ? lidar.sigma_near_m : lidar.sigma_far_m;
}

LidarRenderer::LidarRenderer(const World& world, const LidarModel& model,
                             std::vector<int> mover_ids, uint64_t seed)
    : model_(model), mover_ids_(std::move(mover_ids)), seed_(seed), scene_(world, 3) {}

LidarScan LidarRenderer::Scan(const ScanState& state) {
  const int beams = model_.beams;
  if (int(state.world_from_lidar.size()) != beams) {
    throw std::invalid_argument("LidarRenderer::Scan: one lidar pose per beam expected");
  }
  scene_.SetMoverPoses(
      {state.world_from_objects[0], state.world_from_objects[1], state.world_from_objects[2]});
  LidarScan scan;
  scan.index = state.index;
  scan.time_s = state.time_s;
  scan.ranges.resize(beams);
  scan.instance.resize(beams);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  const double angle_min = -model_.fov_rad / 2, step = model_.AngleIncrement();
  for (int i = 0; i < beams; ++i) {
    const double angle = angle_min + i * step;
    const Pose3& world_from_lidar = state.world_from_lidar[i];
    const Vec3 origin = world_from_lidar.translation();
    const Vec3 dir = world_from_lidar.linear() * Vec3(std::cos(angle), std::sin(angle), 0);
    RTCRayHit rh;
    rh.ray.org_x = float(origin.x()), rh.ray.org_y = float(origin.y());
    rh.ray.org_z = float(origin.z());
    rh.ray.dir_x = float(dir.x()), rh.ray.dir_y = float(dir.y()), rh.ray.dir_z = float(dir.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = float(model_.range_max_m);
    rh.ray.time = beams > 1 ? float(i) / float(beams - 1) : 0.5f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_.top(), &context, &rh);
    ++rays_cast_;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      scan.ranges[i] = std::numeric_limits<float>::infinity();
      scan.instance[i] = LidarScan::kNoReturn;
      continue;
    }
    const unsigned inst = rh.hit.instID[0];
    scan.instance[i] = uint16_t(inst == EmbreeScene::kStaticInstance ? 0 : mover_ids_[inst - 1]);
    const double range = rh.ray.tfar;
    if (range < model_.range_min_m) {
      scan.ranges[i] = -std::numeric_limits<float>::infinity();
      continue;
    }
    const double noisy =
        model_.noise ? range + LidarSigma(model_, range) * KeyedGaussian(seed_, state.index, i)
                     : range;
    // Noise cannot take a return out of the sensor's window.
    scan.ranges[i] = float(std::clamp(noisy, model_.range_min_m, model_.range_max_m));
  }
  return scan;
}

}  // namespace sim
