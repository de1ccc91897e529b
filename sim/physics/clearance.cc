#include "sim/physics/clearance.h"

#include <algorithm>

namespace sim {

Footprint Corners(const Pose3& world_from_body, const Vec2& half) {
  Footprint f;
  const Vec2 local[4] = {
      {-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()}, {-half.x(), half.y()}};
  for (int i = 0; i < 4; ++i)
    f[i] = (world_from_body * Vec3(local[i].x(), local[i].y(), 0)).head<2>();
  return f;
}

bool Apart(const Footprint& a, const Footprint& b, double margin) {
  for (const Footprint* f : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Vec2 edge = (*f)[(i + 1) % 4] - (*f)[i];
      const Vec2 axis = Vec2(edge.y(), -edge.x()).normalized();
      double a_min = 1e30, a_max = -1e30, b_min = 1e30, b_max = -1e30;
      for (const Vec2& p : a)
        a_min = std::min(a_min, p.dot(axis)), a_max = std::max(a_max, p.dot(axis));
      for (const Vec2& p : b)
        b_min = std::min(b_min, p.dot(axis)), b_max = std::max(b_max, p.dot(axis));
      if (a_max + margin <= b_min || b_max + margin <= a_min) return true;
    }
  }
  return false;
}

std::vector<Footprint> Sweep(const Motion& motion, const Vec2& half, double duration, double dt) {
  std::vector<Footprint> sweep;
  for (double t = 0; t <= duration + 1e-9; t += dt)
    sweep.push_back(Corners(motion.PoseAt(t), half));
  return sweep;
}

bool ClearOfWalls(const std::vector<Footprint>& sweep, const FloorOutline& outline,
                  double clearance) {
  for (const Footprint& f : sweep) {
    for (int i = 0; i < 4; ++i) {
      for (double s : {0.0, 0.5}) {  // corners and edge midpoints
        const Vec2 p = f[i] + s * (f[(i + 1) % 4] - f[i]);
        if (!outline.Contains(p) || outline.DistanceToWall(p) < clearance) return false;
      }
    }
  }
  return true;
}

bool ClearOfEachOther(const std::vector<Footprint>& a, const std::vector<Footprint>& b,
                      double clearance) {
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (!Apart(a[i], b[i], clearance)) return false;
  }
  return true;
}

}  // namespace sim
