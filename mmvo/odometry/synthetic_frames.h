// Test scenes for tracking without images: random 3D points with random descriptors seen by a
// stereo camera moving along a known path, turned straight into StereoFrames (exact or noisy
// pixels, stereo depth from the noisy disparity, a few descriptor bits flipped).
#pragma once

#include <random>
#include <vector>

#include "mmvo/frontend/stereo_frame.h"

namespace mmvo::testing {

struct SyntheticWorld {
  std::vector<Vec3> points_world;
  std::vector<Descriptor> descriptors;
};

// Points on the walls, floor and ceiling of a 2.4 m wide corridor along +z (optical frame:
// x right, y down), from z = -2 to z = length.
inline SyntheticWorld MakeCorridor(int count, double length, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(-2.0, length), across(-1.2, 1.2), up(-1.5, 1.0);
  std::uniform_int_distribution<uint64_t> bits;
  SyntheticWorld world;
  for (int i = 0; i < count; ++i) {
    const int side = i % 4;
    const double z = along(rng);
    Vec3 p = side == 0   ? Vec3(-1.2, up(rng), z)
             : side == 1 ? Vec3(1.2, up(rng), z)
             : side == 2 ? Vec3(across(rng), 1.0, z)
                         : Vec3(across(rng), -1.5, z);
    world.points_world.push_back(p);
    world.descriptors.push_back({bits(rng), bits(rng), bits(rng), bits(rng)});
  }
  return world;
}

inline StereoFrame ObserveWorld(const SyntheticWorld& world, const StereoRig& rig,
                                const Pose3& world_from_cam, int index, double pixel_noise,
                                uint32_t seed) {
  std::mt19937 rng(seed + 7919u * uint32_t(index));
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> bit(0, 255);
  StereoFrame frame;
  frame.index = index;
  frame.time_s = index / 30.0;
  const Pose3 cam_from_world = world_from_cam.inverse();
  for (size_t i = 0; i < world.points_world.size(); ++i) {
    const Vec3 p = cam_from_world * world.points_world[i];
    if (p.z() < 0.5 || p.z() > 20) continue;
    Vec2 pixel = rig.left.Project(p);
    double disparity = rig.Disparity(p.z());
    if (pixel_noise > 0)
      pixel += Vec2(noise(rng), noise(rng)) * pixel_noise, disparity += noise(rng) * pixel_noise;
    if (pixel.x() < 12 || pixel.y() < 12 || pixel.x() > rig.left.width - 12 ||
        pixel.y() > rig.left.height - 12) {
      continue;
    }
    FrameFeature f;
    f.pixel = pixel;
    f.u_right = pixel.x() - disparity;
    f.point_cam = rig.left.Unproject(pixel, rig.left.fx * rig.baseline_m / disparity);
    f.sigma_z_m = 0.01;
    f.descriptor = world.descriptors[i];
    f.descriptor[bit(rng) / 64] ^= uint64_t{1} << (bit(rng) % 64);  // appearance noise
    frame.features.push_back(f);
  }
  frame.grid = FeatureGrid(frame.features, rig.left.width, rig.left.height, 16);
  return frame;
}

}  // namespace mmvo::testing
