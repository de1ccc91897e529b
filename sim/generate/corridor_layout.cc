#include "sim/generate/corridor_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sim {
namespace {

constexpr double kBehindStartM = 2;  // corridor behind the robot's start [m]

Vec2 Turned(const Vec2& heading, int turn) {
  return turn > 0 ? LeftNormal(heading) : -LeftNormal(heading);
}

// A hall at the end of a U must clear its first leg: a wider middle leg.
constexpr double kMiddleForHallM = 7;

std::vector<double> LegLengths(const GenerateOptions& o, bool with_hall, Draw& draw) {
  const double total = o.length_m;
  const double split = draw.Uniform(0.35, 0.65);
  switch (o.shape) {
    case CorridorShape::kStraight:
      return {total};
    case CorridorShape::kL:
      return {split * total, (1 - split) * total};
    case CorridorShape::kS:
    case CorridorShape::kU: {
      const double room = total - 2 * o.min_leg_m;
      double lo = MiddleMin(o);
      if (with_hall && o.shape == CorridorShape::kU)
        lo = std::max(lo, std::min(kMiddleForHallM, room));
      const double hi = std::max(lo, std::min(std::max(8.0, lo + 1), room));
      const double middle = draw.Uniform(lo, hi), rest = total - middle;
      return {split * rest, middle, (1 - split) * rest};
    }
  }
  return {total};
}

std::vector<int> Turns(CorridorShape shape, Draw& draw) {
  const int d = draw.Coin() ? 1 : -1;
  switch (shape) {
    case CorridorShape::kStraight:
      return {};
    case CorridorShape::kL:
      return {d};
    case CorridorShape::kS:
      return {d, -d};
    case CorridorShape::kU:
      return {d, d};
  }
  return {};
}

// The rectangle of leg k's corridor (its centre line from..to, grown by `grow` all round).
Footprint LegRectangle(const Vec2& from, const Vec2& to, double width, double grow) {
  const Vec2 along = (to - from).normalized();
  const Vec2 centre = (from + to) / 2;
  Pose3 pose = Pose3::Identity();
  pose.linear() = Eigen::AngleAxisd(std::atan2(along.y(), along.x()), Vec3::UnitZ()).matrix();
  pose.translation() = Vec3(centre.x(), centre.y(), 0);
  return Corners(pose, Vec2((to - from).norm() / 2 + grow, width / 2 + grow));
}

// A hall beyond the last leg, as wide as it can be without touching the other legs' corridors;
// none when that is narrower than 4 m.
std::optional<OpenArea> DrawHall(const Layout& layout, Draw& draw) {
  const size_t legs = layout.width.size();
  const Vec2 end = layout.path.back(), heading = (end - layout.path[legs - 1]).normalized();
  const Vec2 edge = end - kIntoHallM * heading;
  OpenArea hall;
  hall.name = "hall";
  const double depth = draw.Uniform(7, 10);
  double across = draw.Uniform(6, 9);
  hall.yaw_rad = std::atan2(heading.y(), heading.x());
  hall.centre = edge + heading * (depth / 2);
  for (; across >= 4; across -= 0.5) {
    const Footprint room = LegRectangle(edge, edge + depth * heading, across, 0);
    bool apart = true;
    for (size_t k = 0; k + 1 < legs; ++k) {
      apart =
          apart &&
          Apart(room, LegRectangle(layout.path[k], layout.path[k + 1], layout.width[k], 1.0), 0);
    }
    if (apart) break;
  }
  if (across < 4) return std::nullopt;
  hall.size = Vec2(depth, across);
  return hall;
}

TextureSpec WallTexture(Draw& draw) {
  static const char* const kWalls[] = {"brick", "concrete", "plaster"};
  const int pick = draw.Index(3);
  TextureSpec spec{kWalls[pick], uint64_t(draw.Index(1000)) + 1};
  // The paper sequences' walls: brick and concrete at contrast 2-2.5, plain plaster.
  if (pick < 2) spec.contrast = draw.Uniform(2.0, 2.5);
  return spec;
}

// A prop on a corridor's wall from at_m every every_m (0: once) to until_m; size: width,
// height, depth [m]; elevation: its centre above the floor [m].
Prop WallProp(Prop::Type type, const Corridor& corridor, int side, double at_m, double every_m,
              double until_m, const Vec3& size, double elevation, const TextureSpec& texture) {
  Prop prop;
  prop.type = type;
  prop.corridor = corridor.name;
  prop.side = side;
  prop.at_m = at_m;
  prop.every_m = every_m;
  prop.until_m = until_m;
  prop.width_m = size.x(), prop.height_m = size.y(), prop.depth_m = size.z();
  prop.elevation_m = elevation;
  prop.texture = texture;
  return prop;
}

// Doors along one wall, posters along the other, a notice board between two doors: the
// density of the paper's sequences (a door every 5-7 m, a poster every 3-4 m).
void AddProps(const Corridor& corridor, double keep_from, double keep_to, Draw& draw,
              std::vector<Prop>* props) {
  if (keep_to - keep_from < 2) return;
  const int door_side = draw.Coin() ? 1 : -1;
  // One draw per statement: the order of function arguments is the compiler's.
  const double door_at = keep_from + draw.Uniform(0.5, 2.5), door_every = draw.Uniform(5, 7);
  const TextureSpec wood{"wood", uint64_t(draw.Index(1000)) + 1};
  const Prop door = WallProp(Prop::Type::kDoor, corridor, door_side, door_at, door_every, keep_to,
                             Vec3(0.9, 2.05, 0.04), 1.025, wood);
  if (door.at_m <= keep_to) props->push_back(door);
  const double poster_at = keep_from + draw.Uniform(0.5, 2), poster_every = draw.Uniform(3, 4);
  const TextureSpec print{"poster", uint64_t(draw.Index(1000)) + 1};
  const Prop poster = WallProp(Prop::Type::kPoster, corridor, -door_side, poster_at, poster_every,
                               keep_to, Vec3(0.6, 0.85, 0.003), 1.5, print);
  if (poster.at_m <= keep_to) props->push_back(poster);
  const double board_at = door.at_m + door.every_m / 2;
  if (board_at + 1 <= keep_to) {
    props->push_back(WallProp(Prop::Type::kNoticeBoard, corridor, door_side, board_at, 0, -1,
                              Vec3(1.2, 0.9, 0.02), 1.4,
                              TextureSpec{"noticeboard", uint64_t(draw.Index(1000)) + 1}));
  }
}

}  // namespace

std::string Format(const char* format, double a, double b, double c) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

double MiddleMin(const GenerateOptions& o) { return std::max(4.0, o.max_width_m + 1.0); }

Layout DrawLayout(const GenerateOptions& o, bool with_hall, Draw& draw) {
  Layout layout;
  const std::vector<double> lengths = LegLengths(o, with_hall, draw);
  const std::vector<int> turns = Turns(o.shape, draw);
  Vec2 at = Vec2::Zero(), heading = Vec2::UnitX();
  layout.path.push_back(at);
  for (size_t k = 0; k < lengths.size(); ++k) {
    layout.width.push_back(draw.Uniform(o.min_width_m, o.max_width_m));
    at += lengths[k] * heading;
    layout.path.push_back(at);
    if (k < turns.size()) heading = Turned(heading, turns[k]);
  }
  if (with_hall) layout.hall = DrawHall(layout, draw);
  return layout;
}

// One straight corridor per leg, overlapping its neighbours by their half widths so the
// corners are closed squares; the first reaches behind the robot's start, the last past the
// path's end (or to the hall's edge).
FloorPlan BuildFloorPlan(const Layout& layout, Draw& draw, std::vector<std::string>* lines) {
  FloorPlan plan;
  const size_t legs = layout.width.size();
  const TextureSpec floor{"tiles", uint64_t(draw.Index(1000)) + 1, 1.0, 2.0};
  const TextureSpec ceiling{"ceiling_tiles", uint64_t(draw.Index(1000)) + 1};
  const double height = draw.Uniform(2.5, 3.0);
  for (size_t k = 0; k < legs; ++k) {
    const Vec2 from = layout.path[k], to = layout.path[k + 1];
    const Vec2 along = (to - from).normalized();
    const double back = k == 0 ? kBehindStartM : layout.width[k - 1] / 2;
    const double ahead = k + 1 < legs  ? layout.width[k + 1] / 2
                         : layout.hall ? -kIntoHallM
                                       : draw.Uniform(3, 6);  // the end wall in view
    Corridor c;
    c.name = "leg" + std::to_string(k + 1);
    c.centre_line = {from - back * along, to + ahead * along};
    c.width_m = layout.width[k];
    c.height_m = height;
    c.wall = WallTexture(draw);
    c.floor = floor;
    c.ceiling = ceiling;
    plan.corridors.push_back(c);
    const double length = (c.centre_line[1] - c.centre_line[0]).norm();
    AddProps(c, std::max(back, 0.0) + 1.0, length - std::max(ahead, 0.0) - 1.0, draw, &plan.props);
    lines->push_back(Format("leg %.0f: ", double(k + 1)) +
                     Format("%.1f m of path, %.1f m wide, ", (to - from).norm(), c.width_m) +
                     c.wall.name + " walls");
  }
  if (layout.hall) {
    OpenArea hall = *layout.hall;
    hall.height_m = height;
    hall.wall = WallTexture(draw);
    hall.floor = floor;
    hall.ceiling = ceiling;
    plan.open_areas.push_back(hall);
    lines->push_back(Format("hall: %.1f x %.1f m at the path's end, the path %.1f m into it",
                            hall.size.x(), hall.size.y(), kIntoHallM));
  }
  plan.lighting.spacing_m = 3.0;
  return plan;
}

}  // namespace sim
