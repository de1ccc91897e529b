// The batched shading, lighting and sensor give, lane by lane, the bits of the one-at-a-time
// code: the images do not change when the renderer shades a packet at once.
#include "sim/render/shading.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "sim/render/embree_scene.h"
#include "sim/render/random.h"
#include "sim/render/sensor.h"
#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

uint32_t Bits(float x) { return std::bit_cast<uint32_t>(x); }

TEST(LightGrid, BatchEqualsOnePointAtATime) {
  std::vector<PointLight> panels;
  for (int i = 0; i < 12; ++i) {
    panels.push_back({Vec3f(1.5f * i - 3.0f, 0.4f * (i % 3) - 0.4f, 2.6f), 1.0f + 0.1f * i});
  }
  const LightGrid grid(panels, 0.2f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> x(-9.0f, 20.0f), y(-4.0f, 4.0f), z(0.0f, 2.7f),
      unit(-1.0f, 1.0f), jitter(-0.05f, 0.05f);
  for (int trial = 0; trial < 200; ++trial) {
    alignas(64) float p[3][16], n[3][16], batch[16];
    const Vec3f centre(x(rng), y(rng), z(rng));  // half the trials: a 4x4 block's spread
    for (int i = 0; i < 16; ++i) {
      const Vec3f point = trial % 2 ? Vec3f(x(rng), y(rng), z(rng))
                                    : Vec3f(centre + Vec3f(jitter(rng), jitter(rng), jitter(rng)));
      const Vec3f normal = Vec3f(unit(rng), unit(rng), unit(rng)).normalized();
      for (int a = 0; a < 3; ++a) p[a][i] = point[a], n[a][i] = normal[a];
    }
    const float* const point[3] = {p[0], p[1], p[2]};
    const float* const normal[3] = {n[0], n[1], n[2]};
    grid.IrradianceBatch(point, normal, batch);
    for (int i = 0; i < 16; ++i) {
      const float one =
          grid.Irradiance(Vec3f(p[0][i], p[1][i], p[2][i]), Vec3f(n[0][i], n[1][i], n[2][i]));
      ASSERT_EQ(Bits(batch[i]), Bits(one)) << "trial " << trial << " lane " << i;
    }
  }
}

TEST(Sensor, BlockEqualsOnePixelAtATime) {
  for (bool noise : {false, true}) {
    CameraModel camera;
    camera.width = 30, camera.height = 11;  // partial blocks at the right and bottom edges
    camera.cx = 14.2, camera.cy = 5.7;
    camera.noise = noise;
    const Sensor sensor(camera);
    const uint64_t key = HashKey(7, 3, 1, uint64_t(RandomPurpose::kSensorNoise));
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> light(-0.1f, 2.0f);
    for (int by = 0; by < camera.height; by += 4) {
      for (int bx = 0; bx < camera.width; bx += 4) {
        alignas(64) float radiance[16];
        alignas(64) uint8_t value[16];
        for (float& r : radiance) r = light(rng);
        sensor.ExposeBlock(radiance, bx, by, key, value);
        for (int i = 0; i < 16; ++i) {
          const int x = std::min(bx + (i & 3), camera.width - 1);
          const int y = std::min(by + (i >> 2), camera.height - 1);
          ASSERT_EQ(value[i], sensor.Expose(radiance[i], x, y, key))
              << "noise " << noise << " pixel " << x << ", " << y;
        }
      }
    }
  }
}

// The one-hit shading the renderer had before packets, written out plainly.
float ReferenceShade(const ShadeContext& ctx, const SurfaceHit& hit, float footprint_pixels) {
  const World& world = *ctx.world;
  const bool mover = hit.instance != EmbreeScene::kStaticInstance;
  const Face& face = mover ? world.mover_meshes[hit.instance - 1].faces[hit.prim]
                           : world.static_mesh.faces[hit.prim];
  Vec3f local = hit.point, normal = face.normal;
  if (mover) {
    const Mat34f& m = ctx.object_from_world[hit.instance - 1];
    local = m.leftCols<3>() * hit.point + m.col(3);
    normal = ctx.world_from_object_rot[hit.instance - 1] * face.normal;
  }
  const Material& material = world.materials[face.material];
  if (!material.texture) return material.emission;
  const Vec3f d = local - face.origin;
  const float dir_norm2 = hit.dir.squaredNorm();
  const float facing = normal.dot(hit.dir);
  if (facing > 0) normal = -normal;
  const float cos_view = std::max(std::abs(facing) / std::sqrt(dir_norm2), 0.05f);
  const float footprint =
      hit.t * std::sqrt(dir_norm2 / cos_view) * ctx.pixel_footprint * footprint_pixels;
  return material.texture->Sample(d.dot(face.u_axis), d.dot(face.v_axis), footprint) *
         ctx.lights->Irradiance(hit.point, normal);
}

// A corridor with a box in view, cast block by block: packets on one wall, on edges between
// walls, on the box and its silhouette, and with lanes left out.
TEST(Shading, PacketsAndBatchesEqualOneHitAtATime) {
  Scenario scenario = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  testing::AddStaticBox(scenario, 1, Vec2(7.0, 0.3), Vec3(0.6, 0.5, 1.0), 0.4);
  FrameSource source(scenario, true);  // with textures
  const World& world = source.world();
  const FrameTruth truth = source.Truth(0);
  EmbreeScene scene(world, 1);
  scene.SetMoverPoses({truth.world_from_objects});
  const LightGrid lights(world.lights, world.ambient);
  const Mat34f object_from_world =
      truth.world_from_objects[0].inverse().matrix().topRows<3>().cast<float>();
  const Eigen::Matrix3f world_from_object_rot = truth.world_from_objects[0].linear().cast<float>();
  const CameraModel& camera = scenario.camera;
  const ShadeContext ctx = MakeShadeContext(world, lights, &object_from_world,
                                            &world_from_object_rot, 1, 1, float(1.0 / camera.fx));
  const Eigen::Matrix3f rotation = truth.world_from_cam0.linear().cast<float>();
  const Vec3f origin = truth.world_from_cam0.translation().cast<float>();
  int blocks = 0, mover_lanes = 0, lit_lanes = 0;
  ShadeBatch batch;
  for (int by = 0; by + 4 <= camera.height; by += 12) {
    for (int bx = 0; bx + 4 <= camera.width; bx += 12, ++blocks) {
      alignas(64) RTCRayHit16 rh;
      alignas(64) int valid[16];
      for (int i = 0; i < 16; ++i) {
        const float x = bx + (i & 3) + 0.5f, y = by + (i >> 2) + 0.5f;
        const Vec3f d = rotation * Vec3f(float((x - camera.cx) / camera.fx),
                                         float((y - camera.cy) / camera.fy), 1.0f);
        rh.ray.org_x[i] = origin.x(), rh.ray.org_y[i] = origin.y(), rh.ray.org_z[i] = origin.z();
        rh.ray.dir_x[i] = d.x(), rh.ray.dir_y[i] = d.y(), rh.ray.dir_z[i] = d.z();
        rh.ray.tnear[i] = 0.0f, rh.ray.tfar[i] = 1e30f, rh.ray.time[i] = 0.0f;
        rh.ray.mask[i] = 0xFFFFFFFF, rh.ray.flags[i] = 0;
        rh.hit.geomID[i] = rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        valid[i] = (blocks % 7 == 3 && i % 5 == 0) ? 0 : -1;  // some packets leave lanes out
      }
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      rtcIntersect16(valid, scene.top(), &context, &rh);
      alignas(64) float packet[16];
      ShadePacket(ctx, rh, valid, packet);
      batch.Clear();
      std::vector<float> expected(16, 0.0f);
      for (int i = 0; i < 16; ++i) {
        SurfaceHit hit;
        if (!valid[i] || !GetHit(rh, i, hit)) continue;
        mover_lanes += hit.instance != EmbreeScene::kStaticInstance;
        expected[i] = ReferenceShade(ctx, hit, 1.0f);
        lit_lanes += expected[i] > 0.05f;
        batch.Add(hit, 1.0f);
      }
      std::vector<float> batched(size_t(batch.size()));
      batch.Shade(ctx, batched.data());
      for (int i = 0, k = 0; i < 16; ++i) {
        ASSERT_EQ(Bits(packet[i]), Bits(expected[i]))
            << "block " << bx << ", " << by << " lane " << i;
        SurfaceHit hit;
        if (!valid[i] || !GetHit(rh, i, hit)) continue;
        ASSERT_EQ(Bits(batched[k++]), Bits(expected[i])) << "batched, lane " << i;
      }
    }
  }
  EXPECT_GT(mover_lanes, 50) << "the box should be in view";
  EXPECT_GT(lit_lanes, 12 * blocks) << "most lanes should hit textured, lit surfaces";
}

}  // namespace
}  // namespace sim
