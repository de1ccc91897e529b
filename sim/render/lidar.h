// The 2D lidar: one Embree ray per beam in the scan plane, each cast from the lidar's pose at
// the beam's own time (the robot moves during a sweep) against the movers at that time (the
// scene's three motion steps span the sweep, first, middle and last beam). Range noise is
// Gaussian, keyed by (seed, purpose, scan, beam), so scans do not depend on threads.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "sim/render/embree_scene.h"
#include "sim/scenario/scenario.h"
#include "sim/world/world.h"

namespace sim {

// Poses of one scan: the lidar per beam, the movers at the first, middle and last beam.
struct ScanState {
  int index = 0;
  double time_s = 0;                         // first beam [s]
  std::vector<Pose3> world_from_lidar;       // per beam
  std::vector<Pose3> world_from_objects[3];  // per mover, in scenario order
};

struct LidarScan {
  int index = 0;
  double time_s = 0;               // first beam [s]; beam i at time_s + i * time_increment
  std::vector<float> ranges;       // [m]; +inf no return within range_max, -inf closer than
                                   // range_min (REP 117)
  std::vector<uint16_t> instance;  // per beam: 0 static scene, k mover id, kNoReturn
  static constexpr uint16_t kNoReturn = std::numeric_limits<uint16_t>::max();
};

class LidarRenderer {
 public:
  LidarRenderer(const World& world, const LidarModel& model, std::vector<int> mover_ids,
                uint64_t seed);
  LidarScan Scan(const ScanState& state);
  uint64_t rays_cast() const { return rays_cast_; }

 private:
  LidarModel model_;
  std::vector<int> mover_ids_;
  uint64_t seed_;
  EmbreeScene scene_;
  uint64_t rays_cast_ = 0;
};

// base_from_lidar of the scenario's lidar mounting (x forward, y left, z up, REP 103).
Pose3 BaseFromLidar(const LidarModel& lidar);

// Range noise standard deviation at a true range [m].
double LidarSigma(const LidarModel& lidar, double range_m);

}  // namespace sim
