#include "sim/world/props.h"

#include <cmath>

#include "sim/scenario/scenario_yaml.h"
#include "sim/world/polyline.h"

namespace sim {
namespace {

constexpr double kOnWallTolerance_m = 0.01;

const Corridor& FindCorridor(const Scenario& scenario, const Prop& prop) {
  for (const Corridor& c : scenario.floor_plan.corridors) {
    if (c.name == prop.corridor) return c;
  }
  throw ScenarioError(prop.where + ": prop names corridor '" + prop.corridor +
                      "', which the floor plan does not have");
}

// The prop's wall under both its ends and its middle, a little above the skirting.
bool StandsOnWall(const FloorOutline& outline, const Vec2& wall_point, const Vec2& tangent,
                  double half_width) {
  for (double f : {-1.0, 0.0, 1.0}) {
    if (outline.DistanceToWall(wall_point + tangent * (f * half_width)) > kOnWallTolerance_m) {
      return false;
    }
  }
  return true;
}

struct Placement {
  Vec2 wall_point;
  Vec2 tangent;
  Vec2 inward;
};

void AddOne(const Prop& prop, const Placement& at, double height, double elevation,
            uint32_t material, float u_offset, Mesh& mesh) {
  const Vec2 centre = at.wall_point + at.inward * (prop.depth_m / 2);
  Eigen::Matrix3f axes;
  axes.col(0) = Vec3f(float(at.tangent.x()), float(at.tangent.y()), 0);
  axes.col(1) = Vec3f(float(at.inward.x()), float(at.inward.y()), 0);
  axes.col(2) = Vec3f::UnitZ();
  const Vec3f half(float(prop.width_m / 2), float(prop.depth_m / 2), float(height / 2));
  mesh.AddBox(Vec3f(float(centre.x()), float(centre.y()), float(elevation)), axes, half, material,
              u_offset);
}

}  // namespace

void AddProps(const Scenario& scenario, const FloorOutline& outline, MaterialTable& materials,
              Mesh& mesh) {
  for (const Prop& prop : scenario.floor_plan.props) {
    const Corridor& corridor = FindCorridor(scenario, prop);
    const Polyline centre(corridor.centre_line);
    // A pillar with no height given spans floor to ceiling.
    const bool full_height = prop.type == Prop::Type::kPillar && prop.height_m <= 0;
    const double height = full_height ? corridor.height_m : prop.height_m;
    const double elevation = full_height ? corridor.height_m / 2 : prop.elevation_m;
    const uint32_t material = materials.Get(prop.texture);
    const double until = prop.until_m < 0 ? centre.Length() : prop.until_m;
    const bool repeated = prop.every_m > 0;
    if (prop.at_m < 0 || prop.at_m > centre.Length()) {
      throw ScenarioError(prop.where + ": prop at " + std::to_string(prop.at_m) +
                          " m lies outside corridor '" + corridor.name + "' (length " +
                          std::to_string(centre.Length()) + " m)");
    }
    for (double s = prop.at_m; s <= until + 1e-9; s += repeated ? prop.every_m : 1e18) {
      const Vec2 tangent = centre.TangentAt(s);
      const Vec2 normal = LeftNormal(tangent) * double(prop.side);
      const Placement at{centre.PointAt(s) + normal * (corridor.width_m / 2), tangent, -normal};
      if (!StandsOnWall(outline, at.wall_point, tangent, prop.width_m / 2)) {
        if (repeated) continue;
        throw ScenarioError(prop.where + ": prop at " + std::to_string(s) + " m along corridor '" +
                            corridor.name + "' does not stand on a wall (corner or opening)");
      }
      AddOne(prop, at, height, elevation, material, float(s), mesh);
    }
  }
}

}  // namespace sim
