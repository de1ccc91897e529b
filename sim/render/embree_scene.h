// The world in Embree: the static mesh's BVH is built once in its own scene; each mover is an
// instance of its own box scene whose transform is set per frame, so a frame only rebuilds the
// top-level BVH over (movers + 1) instances.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "sim/world/world.h"

namespace sim {

class EmbreeScene {
 public:
  // time_steps: 1 (no motion blur) or 3 (shutter open, frame centre, shutter close).
  EmbreeScene(const World& world, int time_steps);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // world_from_object per mover and per time step ([step][mover]); commits the top scene.
  void SetMoverPoses(const std::vector<std::vector<Pose3>>& poses_per_step);

  RTCScene top() const { return top_; }
  int time_steps() const { return time_steps_; }
  // Instance geometry id of the static scene in the top scene; mover k has id k + 1.
  static constexpr unsigned kStaticInstance = 0;

 private:
  RTCScene MakeMeshScene(const Mesh& mesh);
  RTCGeometry AddInstance(RTCScene scene, unsigned id);

  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr;
  RTCScene static_ = nullptr;
  std::vector<RTCScene> movers_;
  std::vector<RTCGeometry> mover_instances_;
  int time_steps_ = 1;
};

}  // namespace sim
