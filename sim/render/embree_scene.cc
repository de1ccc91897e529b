#include "sim/render/embree_scene.h"

#include <stdexcept>
#include <string>

namespace sim {
namespace {

void ErrorCallback(void*, RTCError code, const char* message) {
  // Embree reports errors from inside its calls; turn them into exceptions at the next check.
  (void)code;
  (void)message;
}

void CheckDevice(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree error ") + std::to_string(int(error)) + " in " +
                             what);
  }
}

void SetTransform(RTCGeometry geometry, unsigned step, const Pose3& pose) {
  const Eigen::Matrix<float, 3, 4> m = pose.matrix().topRows<3>().cast<float>();
  // Column-major 3x4, as RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR expects.
  float column_major[12];
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) column_major[c * 3 + r] = m(r, c);
  }
  rtcSetGeometryTransform(geometry, step, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, column_major);
}

}  // namespace

EmbreeScene::EmbreeScene(const World& world, int time_steps) : time_steps_(time_steps) {
  if (time_steps != 1 && time_steps != 3) throw std::invalid_argument("time_steps must be 1 or 3");
  // One device per scene object: no global state, several renderers can live in one process.
  // No "threads=N": with TBB tasking Embree would cap the parallelism of the whole process.
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  rtcSetDeviceErrorFunction(device_, ErrorCallback, nullptr);
  static_ = MakeMeshScene(world.static_mesh);
  for (const Mesh& mesh : world.mover_meshes) movers_.push_back(MakeMeshScene(mesh));
  top_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(top_, RTC_BUILD_QUALITY_LOW);  // rebuilt every frame, few prims
  rtcSetSceneFlags(top_, RTC_SCENE_FLAG_DYNAMIC);
  RTCGeometry fixed = AddInstance(static_, kStaticInstance);
  for (int s = 0; s < time_steps_; ++s) SetTransform(fixed, s, Pose3::Identity());
  rtcCommitGeometry(fixed);
  for (size_t k = 0; k < movers_.size(); ++k) {
    RTCGeometry instance = AddInstance(movers_[k], unsigned(k + 1));
    for (int s = 0; s < time_steps_; ++s) SetTransform(instance, s, Pose3::Identity());
    rtcCommitGeometry(instance);
    mover_instances_.push_back(instance);
  }
  rtcCommitScene(top_);
  CheckDevice(device_, "building the scene");
}

EmbreeScene::~EmbreeScene() {
  for (RTCGeometry g : mover_instances_) rtcReleaseGeometry(g);
  if (top_) rtcReleaseScene(top_);
  for (RTCScene s : movers_) rtcReleaseScene(s);
  if (static_) rtcReleaseScene(static_);
  if (device_) rtcReleaseDevice(device_);
}

RTCScene EmbreeScene::MakeMeshScene(const Mesh& mesh) {
  RTCScene scene = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);  // built once: spend the time
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int c = 0; c < 3; ++c) vertices[3 * i + c] = mesh.vertices[i][c];
  }
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int c = 0; c < 3; ++c) indices[3 * i + c] = unsigned(mesh.triangles[i][c]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometryByID(scene, geometry, 0);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  CheckDevice(device_, "building a mesh BVH");
  return scene;
}

RTCGeometry EmbreeScene::AddInstance(RTCScene scene, unsigned id) {
  RTCGeometry instance = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(instance, scene);
  rtcSetGeometryTimeStepCount(instance, unsigned(time_steps_));
  rtcAttachGeometryByID(top_, instance, id);
  if (id == kStaticInstance) rtcReleaseGeometry(instance);  // the scene keeps it alive
  return instance;
}

void EmbreeScene::SetMoverPoses(const std::vector<std::vector<Pose3>>& poses_per_step) {
  if (int(poses_per_step.size()) != time_steps_) {
    throw std::invalid_argument("SetMoverPoses: one pose list per time step expected");
  }
  for (size_t k = 0; k < mover_instances_.size(); ++k) {
    for (int s = 0; s < time_steps_; ++s)
      SetTransform(mover_instances_[k], s, poses_per_step[s][k]);
    rtcCommitGeometry(mover_instances_[k]);
  }
  rtcCommitScene(top_);
  CheckDevice(device_, "updating the movers");
}

}  // namespace sim
