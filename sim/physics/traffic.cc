#include "sim/physics/traffic.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "sim/motion/motion.h"
#include "sim/physics/clearance.h"
#include "sim/texture/texture.h"
#include "sim/world/floor_outline.h"

namespace sim {
namespace {

// `room` in (0, 1]: the share of the stretch range left; it falls as attempts fail, so a crowded
// floor still takes short patrols.
Mover Candidate(const Scenario& base, const TrafficOptions& o, int id, double room, Draw& draw) {
  const auto& corridors = base.floor_plan.corridors;
  const Corridor& corridor = corridors[draw.Index(corridors.size())];
  const int segments = int(corridor.centre_line.size()) - 1;
  const int k = draw.Index(size_t(segments));
  const Vec2 a = corridor.centre_line[k], b = corridor.centre_line[k + 1];
  const double length = (b - a).norm();
  const Vec2 along = (b - a) / length, side(-along.y(), along.x());
  Mover m;
  m.id = id;
  m.name = "traffic_" + std::to_string(id);
  m.size = Vec3(draw.Uniform(o.min_edge_m, o.max_edge_m), draw.Uniform(o.min_edge_m, o.max_edge_m),
                draw.Uniform(o.min_height_m, o.max_height_m));
  const std::vector<std::string>& textures = TextureNames();
  m.texture = TextureSpec{textures[draw.Index(textures.size())], 1000 + uint64_t(id)};
  const double longest = o.min_stretch_m + room * (o.max_stretch_m - o.min_stretch_m);
  const double stretch = std::min(length, draw.Uniform(o.min_stretch_m, longest));
  const double from = draw.Uniform(0, length - stretch);
  const double lane_room = std::max(0.0, corridor.width_m / 2 - m.size.y() / 2 - o.clearance_m);
  const double lane = draw.Uniform(-lane_room, lane_room);
  Vec2 p0 = a + from * along + lane * side, p1 = p0 + stretch * along;
  if (draw.Uniform(0, 1) < 0.5) std::swap(p0, p1);
  m.script.type = MoverScript::Type::kBackForth;
  m.script.waypoints = {p0, p1};
  m.script.speed_mps = draw.Uniform(o.min_speed_mps, o.max_speed_mps);
  m.script.start_s = draw.Uniform(0, o.max_start_s);
  return m;
}

}  // namespace

std::string TrafficOptions::Check() const {
  if (movers < 0) return "movers must be >= 0";
  if (!(min_edge_m > 0 && max_edge_m >= min_edge_m)) return "0 < min_edge_m <= max_edge_m expected";
  if (!(min_height_m > 0 && max_height_m >= min_height_m)) {
    return "0 < min_height_m <= max_height_m expected";
  }
  if (!(min_speed_mps > 0 && max_speed_mps >= min_speed_mps)) {
    return "0 < min_speed_mps <= max_speed_mps expected";
  }
  if (!(min_stretch_m > 0 && max_stretch_m >= min_stretch_m)) {
    return "0 < min_stretch_m <= max_stretch_m expected";
  }
  if (!(max_start_s >= 0 && clearance_m >= 0 && sample_s > 0)) {
    return "max_start_s, clearance_m >= 0 and sample_s > 0 expected";
  }
  if (attempts_per_mover < 1) return "attempts_per_mover must be >= 1";
  if (movers > 65535 || first_id < 1 || first_id > 65535 - movers + 1) {
    return "ids must stay in [1, 65535]";
  }
  return "";
}

Scenario GenerateTraffic(const Scenario& base, const TrafficOptions& o,
                         const std::function<void(int, int)>& progress) {
  mmvo::CheckOptions(o, "traffic options");
  if (base.floor_plan.corridors.empty()) {
    throw std::invalid_argument("traffic: the base scenario has no corridor to drive in");
  }
  Scenario s = base;
  int first_id = o.first_id;
  for (const Mover& m : s.movers) {
    if (m.script.type == MoverScript::Type::kPhysics) {
      throw std::invalid_argument(m.where + ": traffic: the base scenario's mover '" + m.name +
                                  "' is a physics mover; traffic is placed around scripted "
                                  "motions only");
    }
    first_id = std::max(first_id, m.id + 1);  // ids stay unique
  }
  if (first_id + o.movers - 1 > 65535) {
    throw std::invalid_argument("traffic: ids past 65535 (the base's ids end at " +
                                std::to_string(first_id - 1) + ")");
  }
  const FloorOutline outline = BuildFloorOutline(s.floor_plan);
  const RobotMotion robot(s.robot, s.duration_s);
  std::vector<std::vector<Footprint>> placed;
  placed.push_back(Sweep(robot, s.robot.body_size.head<2>() / 2, s.duration_s, o.sample_s));
  for (const Mover& m : s.movers) {
    placed.push_back(
        Sweep(*MakeMoverMotion(m, robot), m.size.head<2>() / 2, s.duration_s, o.sample_s));
  }
  Draw draw(o.seed);
  for (int n = 0; n < o.movers; ++n) {
    bool done = false;
    for (int attempt = 0; attempt < o.attempts_per_mover && !done; ++attempt) {
      const double room = 1.0 - double(attempt) / o.attempts_per_mover;
      Mover m = Candidate(s, o, first_id + n, room, draw);
      const auto sweep =
          Sweep(*MakeMoverMotion(m, robot), m.size.head<2>() / 2, s.duration_s, o.sample_s);
      if (!ClearOfWalls(sweep, outline, o.clearance_m)) continue;
      bool clear = true;
      for (const auto& other : placed)
        clear = clear && ClearOfEachOther(sweep, other, o.clearance_m);
      if (!clear) continue;
      s.movers.push_back(m);
      placed.push_back(sweep);
      done = true;
    }
    if (!done) {
      throw std::runtime_error("traffic: no room for box " + std::to_string(n + 1) + " of " +
                               std::to_string(o.movers) + " after " +
                               std::to_string(o.attempts_per_mover) +
                               " attempts (fewer movers, smaller boxes or a larger floor)");
    }
    if (progress) progress(n + 1, o.movers);
  }
  return s;
}

}  // namespace sim
