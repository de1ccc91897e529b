// The static world built from a scenario's floor plan: triangles with planar texture frames and
// materials, ceiling light sources, the free-space outline of the floor, and one box mesh per
// mover (in its object frame). Pure geometry: the renderer turns it into Embree scenes.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/texture/texture.h"

namespace sim {

using Vec3f = Eigen::Vector3f;

// A surface's material: a texture (albedo) or, for light panels, a constant emitted radiance.
struct Material {
  std::shared_ptr<const Texture> texture;  // null for emitters
  float emission = 0;                      // emitted radiance (1 = white), > 0 for light panels
};

// Per triangle: its material and the planar frame that maps a surface point to texture
// coordinates: u = (p - origin) . u_axis, v = (p - origin) . v_axis [m]. All surfaces of the
// world are planar polygons, so this is exact and cheaper than per-vertex UVs.
struct Face {
  Vec3f origin;
  Vec3f u_axis;
  Vec3f v_axis;
  Vec3f normal;  // unit, pointing to the side the surface is seen from
  uint32_t material = 0;
};

struct Mesh {
  std::vector<Vec3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Face> faces;  // one per triangle

  // Adds a planar quad a-b-c-d (counter-clockwise seen from its front) with the given frame.
  void AddQuad(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d, const Face& face);
  // Adds an oriented box: centre, rotation (columns = box axes), half sizes; faces outward.
  void AddBox(const Vec3f& centre, const Eigen::Matrix3f& axes, const Vec3f& half_size,
              uint32_t material, float u_offset);
};

struct PointLight {
  Vec3f position;   // [m]
  float intensity;  // radiant intensity straight down (emission falls with cos of the angle)
};

// Free space of the floor: outer boundaries and holes as closed polygons (counter-clockwise
// outlines, clockwise holes), so the inside is always to the left of an edge.
struct FloorOutline {
  std::vector<std::vector<Vec2>> loops;
  bool Contains(const Vec2& point) const;
  // Distance from a point to the nearest wall [m].
  double DistanceToWall(const Vec2& point) const;
};

struct World {
  Mesh static_mesh;                // floor, walls, ceiling, props, skirting, light panels
  std::vector<Mesh> mover_meshes;  // per scenario mover, in its object frame
  std::vector<Material> materials;
  std::vector<PointLight> lights;
  FloorOutline outline;
  float ambient = 0.25f;
  float max_height = 3.0f;  // highest ceiling [m]
};

// Builds the world. Throws ScenarioError naming the scenario line for geometry that cannot be
// built (a prop that does not fit its wall, ...).
// textures = false: the geometry only (materials without texels), for the checks and physics.
World BuildWorld(const Scenario& scenario, bool textures = true);

}  // namespace sim
