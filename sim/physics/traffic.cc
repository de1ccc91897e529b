#include "sim/physics/traffic.h"

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "sim/motion/motion.h"
#include "sim/texture/texture.h"
#include "sim/world/floor_outline.h"

namespace sim {
namespace {

// Uniform in [lo, hi) from raw mt19937_64 words (the same numbers on every platform).
class Draw {
 public:
  explicit Draw(uint64_t seed) : generator_(seed) {}
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * double(generator_() >> 11) * 0x1.0p-53;
  }
  int Index(size_t n) { return int(generator_() % n); }

 private:
  std::mt19937_64 generator_;
};

using Footprint = std::array<Vec2, 4>;  // corners, counter-clockwise

Footprint Corners(const Pose3& world_from_body, const Vec2& half) {
  Footprint f;
  const Vec2 local[4] = {
      {-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()}, {-half.x(), half.y()}};
  for (int i = 0; i < 4; ++i)
    f[i] = (world_from_body * Vec3(local[i].x(), local[i].y(), 0)).head<2>();
  return f;
}

// Separating-axis test on two convex quadrilaterals grown by `margin`: true when they are at
// least `margin` apart along some edge normal.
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

// Footprints of a body at every sample time.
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
  for (size_t i = 0; i < a.size(); ++i) {
    if (!Apart(a[i], b[i], clearance)) return false;
  }
  return true;
}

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
