// Free-space outline of a floor plan: every corridor is its centre line offset by half its
// width (mitred corners, flat ends), every open area a rectangle, and the floor is their union
// (Clipper, on a 0.1 mm integer grid).
#include "sim/world/floor_outline.h"

#include <cmath>
#include <polyclipping/clipper.hpp>

namespace sim {
namespace {

constexpr double kClipperScale = 1e4;  // integer units per metre (0.1 mm)

ClipperLib::IntPoint ToInt(const Vec2& p) {
  return {static_cast<ClipperLib::cInt>(std::llround(p.x() * kClipperScale)),
          static_cast<ClipperLib::cInt>(std::llround(p.y() * kClipperScale))};
}

Vec2 FromInt(const ClipperLib::IntPoint& p) {
  return Vec2(p.X / kClipperScale, p.Y / kClipperScale);
}

ClipperLib::Paths CorridorPolygon(const Corridor& corridor) {
  ClipperLib::Path centre;
  for (const Vec2& p : corridor.centre_line) centre.push_back(ToInt(p));
  ClipperLib::ClipperOffset offset;
  // A 4x limit keeps corners up to 150 degrees of turn mitred instead of bevelled.
  offset.MiterLimit = 4.0;
  offset.AddPath(centre, ClipperLib::jtMiter, ClipperLib::etOpenButt);
  ClipperLib::Paths polygon;
  offset.Execute(polygon, corridor.width_m / 2 * kClipperScale);
  return polygon;
}

ClipperLib::Path AreaPolygon(const OpenArea& area) {
  const Vec2 ax(std::cos(area.yaw_rad), std::sin(area.yaw_rad));
  const Vec2 ay(-ax.y(), ax.x());
  const Vec2 hx = ax * area.size.x() / 2;
  const Vec2 hy = ay * area.size.y() / 2;
  return {ToInt(area.centre - hx - hy), ToInt(area.centre + hx - hy), ToInt(area.centre + hx + hy),
          ToInt(area.centre - hx + hy)};
}

}  // namespace

FloorOutline BuildFloorOutline(const FloorPlan& plan) {
  ClipperLib::Clipper clipper;
  for (const Corridor& corridor : plan.corridors) {
    clipper.AddPaths(CorridorPolygon(corridor), ClipperLib::ptSubject, true);
  }
  for (const OpenArea& area : plan.open_areas) {
    clipper.AddPath(AreaPolygon(area), ClipperLib::ptSubject, true);
  }
  ClipperLib::Paths united;
  clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  ClipperLib::CleanPolygons(united, 10);  // drop vertices closer than 1 mm
  FloorOutline outline;
  for (const ClipperLib::Path& path : united) {
    // Clipper returns outer loops counter-clockwise and holes clockwise (y up), which is the
    // convention of FloorOutline: free space always on the left of an edge.
    std::vector<Vec2> loop;
    for (const auto& p : path) loop.push_back(FromInt(p));
    if (loop.size() >= 3) outline.loops.push_back(std::move(loop));
  }
  return outline;
}

}  // namespace sim
