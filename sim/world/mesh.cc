#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/world.h"

namespace sim {

void Mesh::AddQuad(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d,
                   const Face& face) {
  const int first = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), {a, b, c, d});
  triangles.emplace_back(first, first + 1, first + 2);
  triangles.emplace_back(first, first + 2, first + 3);
  faces.push_back(face);
  faces.push_back(face);
}

void Mesh::AddBox(const Vec3f& centre, const Eigen::Matrix3f& axes, const Vec3f& half_size,
                  uint32_t material, float u_offset) {
  // Each face: its outward axis, and the two in-face axes (u, v). Side faces keep v along the
  // box's z so textures stand upright.
  struct FaceAxes {
    int normal, u, v;
    float sign;
  };
  const FaceAxes kFaces[6] = {{0, 1, 2, +1}, {0, 1, 2, -1}, {1, 0, 2, +1},
                              {1, 0, 2, -1}, {2, 0, 1, +1}, {2, 0, 1, -1}};
  for (int i = 0; i < 6; ++i) {
    const FaceAxes& f = kFaces[i];
    const Vec3f n = axes.col(f.normal) * f.sign;
    // Right-handed in-face axes so the quad is counter-clockwise seen from outside.
    Vec3f u = axes.col(f.u);
    const Vec3f v = axes.col(f.v);
    if (u.cross(v).dot(n) < 0) u = -u;
    const Vec3f mid = centre + n * half_size[f.normal];
    const Vec3f du = u * half_size[f.u];
    const Vec3f dv = v * half_size[f.v];
    Face face;
    face.origin = mid - du - dv - u * (u_offset + 1.37f * i);  // shift: faces differ
    face.u_axis = u;
    face.v_axis = v;
    face.normal = n;
    face.material = material;
    AddQuad(mid - du - dv, mid + du - dv, mid + du + dv, mid - du + dv, face);
  }
}

namespace {

// Crossing number of a horizontal ray from the point with one closed loop.
bool CrossesOdd(const std::vector<Vec2>& loop, const Vec2& p) {
  bool inside = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

}  // namespace

bool FloorOutline::Contains(const Vec2& point) const {
  bool inside = false;
  for (const auto& loop : loops) inside ^= CrossesOdd(loop, point);
  return inside;
}

double FloorOutline::DistanceToWall(const Vec2& point) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& loop : loops) {
    for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      best = std::min(best, SegmentDistance(point, loop[j], loop[i]));
    }
  }
  return best;
}

}  // namespace sim
