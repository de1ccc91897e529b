// Clearance of box footprints on the floor over time: the sampled sweeps of scripted motions,
// tested against the walls and against each other. The generators (traffic.h,
// scenario_generator.h) place their boxes by drawing candidates and keeping those these tests
// pass, so what they write is collision-free by construction (and then checked by Bullet).
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/motion/motion.h"
#include "sim/world/world.h"

namespace sim {

// Uniform numbers from raw mt19937_64 words (the same numbers on every platform, unlike the
// standard distributions).
class Draw {
 public:
  explicit Draw(uint64_t seed) : generator_(seed) {}
  // In [lo, hi).
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * double(generator_() >> 11) * 0x1.0p-53;
  }
  // In [0, n).
  int Index(size_t n) { return int(generator_() % n); }
  bool Coin() { return Uniform(0, 1) < 0.5; }

 private:
  std::mt19937_64 generator_;
};

using Footprint = std::array<Vec2, 4>;  // corners, counter-clockwise

// The footprint of a box of half edges `half` (along its x, y) at a pose.
Footprint Corners(const Pose3& world_from_body, const Vec2& half);

// Separating-axis test on two convex quadrilaterals: true when they are at least `margin`
// apart along some edge normal.
bool Apart(const Footprint& a, const Footprint& b, double margin);

// Footprints of a body every `dt` from 0 to `duration` [s].
std::vector<Footprint> Sweep(const Motion& motion, const Vec2& half, double duration, double dt);

// Every corner and edge midpoint of every footprint on the floor and at least `clearance` from
// the walls [m].
bool ClearOfWalls(const std::vector<Footprint>& sweep, const FloorOutline& outline,
                  double clearance);

// Two sweeps of the same times at least `clearance` apart at every time [m].
bool ClearOfEachOther(const std::vector<Footprint>& a, const std::vector<Footprint>& b,
                      double clearance);

}  // namespace sim
