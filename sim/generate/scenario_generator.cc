#include "sim/generate/scenario_generator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "mmvo/io/text_file.h"
#include "sim/generate/mover_drafts.h"
#include "sim/motion/motion.h"
#include "sim/physics/clearance.h"
#include "sim/physics/physics_movers.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "sim/world/floor_outline.h"
#include "sim/world/polyline.h"

namespace sim {
namespace {

constexpr double kDeg = M_PI / 180;

const char* const kShapeNames[] = {"straight", "L", "S", "U"};
const char* const kKindNames[] = {"lead",   "crossing",    "oncoming", "square",
                                  "rotate", "stop_and_go", "physics"};

std::vector<MoverKind> KindsOf(const GenerateOptions& o) {
  std::vector<MoverKind> kinds;
  for (int i = 0; i < o.movers; ++i) {
    kinds.push_back(o.kinds.empty() ? AllMoverKinds()[size_t(i) % AllMoverKinds().size()]
                                    : o.kinds[size_t(i) % o.kinds.size()]);
  }
  return kinds;
}

Robot MakeRobot(const Layout& layout, const GenerateOptions& o) {
  Robot robot;
  robot.mode = Robot::Mode::kFollowPath;
  robot.path = layout.path;
  robot.speed_mps = o.robot_speed_mps;
  robot.max_accel_mps2 = 0.4;
  robot.max_turn_rate_rad_s = 30 * kDeg;
  robot.start_delay_s = 1.0;
  return robot;
}

// A mover's motion among the movers of `s` placed so far: its script, or for a physics box its
// Bullet trajectory (the others do not touch it: they are kept clear of it). The static world
// (`world`, geometry only, built on first use) is the same for every box.
std::unique_ptr<Motion> MotionOf(const Scenario& s, const Mover& m, const RobotMotion& robot,
                                 std::optional<World>* world) {
  if (m.script.type != MoverScript::Type::kPhysics) return MakeMoverMotion(m, robot);
  Scenario trial = s;
  trial.movers.push_back(m);
  if (!*world) *world = BuildWorld(s, /*textures=*/false);
  std::vector<std::unique_ptr<Motion>> motions = MakeAllMoverMotions(trial, **world, robot);
  return std::move(motions.back());
}

// Whether a mover on `motion` stays clear of the walls and of every sweep in `placed`; its
// sweep in `sweep` (optional).
bool Clear(const Motion& motion, const Mover& m, double duration_s, const FloorOutline& outline,
           const std::vector<std::vector<Footprint>>& placed, const GenerateOptions& o,
           std::vector<Footprint>* sweep = nullptr) {
  std::vector<Footprint> own = Sweep(motion, m.size.head<2>() / 2, duration_s, o.sample_s);
  if (!ClearOfWalls(own, outline, o.clearance_m)) return false;
  for (const auto& other : placed) {
    if (!ClearOfEachOther(own, other, o.clearance_m)) return false;
  }
  if (sweep) *sweep = std::move(own);
  return true;
}

// The scenario of one layout with every mover placed, or the reason one found no room.
struct Attempt {
  std::optional<GeneratedScenario> generated;
  std::string failure;
};

Attempt TryLayout(const GenerateOptions& o, const std::vector<MoverKind>& kinds, Draw& draw,
                  const std::function<void(int, int)>& progress) {
  bool wants_hall = false;
  for (MoverKind k : kinds) wants_hall = wants_hall || k == MoverKind::kSquare;
  const Layout layout = DrawLayout(o, wants_hall, draw);
  if (wants_hall && !layout.hall) return {std::nullopt, "no room for a hall at the path's end"};
  GeneratedScenario g;
  Scenario& s = g.scenario;
  s.floor_plan = BuildFloorPlan(layout, draw, &g.layout);
  s.robot = MakeRobot(layout, o);
  s.seed = uint64_t(draw.Index(1u << 30)) + 1;
  // Integrated well past its end (a motion holds its last pose), so the sequence's length can
  // follow from when the robot stops.
  const RobotMotion robot(s.robot, o.length_m / o.robot_speed_mps * 3 + 60);
  s.duration_s = std::ceil(robot.EndTime() + 2.0);
  const FloorOutline outline = BuildFloorOutline(s.floor_plan);
  const Polyline path(layout.path);
  const Site site{layout, path, robot, o};
  std::vector<std::vector<Footprint>> placed;
  placed.push_back(Sweep(robot, s.robot.body_size.head<2>() / 2, s.duration_s, o.sample_s));
  std::optional<World> world;
  for (size_t i = 0; i < kinds.size(); ++i) {
    const int nth = int(std::count(kinds.begin(), kinds.begin() + long(i), kinds[i]));
    bool done = false;
    for (int attempt = 0; attempt < o.attempts_per_mover && !done; ++attempt) {
      Candidate c = Draft(kinds[i], site, nth, draw);
      if (!c) continue;
      Mover& m = c->first;
      m.id = int(i) + 1;
      m.name = KindName(kinds[i]) + "_" + std::to_string(m.id);
      m.texture = TextureSpec{"crate", uint64_t(draw.Index(1000)) + 1};
      if (kinds[i] == MoverKind::kPhysics &&
          !Clear(ExpectedSlide(m.script), m, s.duration_s, outline, placed, o)) {
        continue;  // not worth Bullet's time
      }
      const std::unique_ptr<Motion> motion = MotionOf(s, m, robot, &world);
      std::vector<Footprint> sweep;
      if (!Clear(*motion, m, s.duration_s, outline, placed, o, &sweep)) continue;
      s.movers.push_back(m);
      placed.push_back(sweep);
      g.movers.push_back({m.id, kinds[i], c->second});
      done = true;
    }
    if (!done) {
      return {std::nullopt, "mover " + std::to_string(i + 1) + " (" + KindName(kinds[i]) +
                                ") found no clear place in " +
                                std::to_string(o.attempts_per_mover) + " attempts"};
    }
    if (progress) progress(int(i) + 1, int(kinds.size()));
  }
  return {std::move(g), ""};
}

}  // namespace

std::string ShapeName(CorridorShape shape) { return kShapeNames[int(shape)]; }

CorridorShape ParseShape(const std::string& name) {
  for (int i = 0; i < 4; ++i) {
    if (name == kShapeNames[i]) return CorridorShape(i);
  }
  throw std::invalid_argument("unknown corridor shape '" + name + "' (known: straight, L, S, U)");
}

std::string KindName(MoverKind kind) { return kKindNames[int(kind)]; }

MoverKind ParseKind(const std::string& name) {
  std::string known;
  for (int i = 0; i < 7; ++i) {
    if (name == kKindNames[i]) return MoverKind(i);
    known += std::string(i ? ", " : "") + kKindNames[i];
  }
  throw std::invalid_argument("unknown mover kind '" + name + "' (known: " + known + ")");
}

const std::vector<MoverKind>& AllMoverKinds() {
  static const std::vector<MoverKind> kinds = {
      MoverKind::kLead,   MoverKind::kCrossing,  MoverKind::kOncoming, MoverKind::kSquare,
      MoverKind::kRotate, MoverKind::kStopAndGo, MoverKind::kPhysics};
  return kinds;
}

std::string GenerateOptions::Check() const {
  if (!(min_width_m >= 1.5 && max_width_m >= min_width_m && max_width_m <= 6)) {
    return "1.5 <= min_width_m <= max_width_m <= 6 expected";
  }
  if (!(min_leg_m >= 3)) return "min_leg_m must be >= 3";
  const int legs = shape == CorridorShape::kStraight ? 1 : shape == CorridorShape::kL ? 2 : 3;
  const double shortest = legs == 3 ? 2 * min_leg_m + MiddleMin(*this) : legs * min_leg_m;
  if (!(length_m >= shortest && length_m <= 500)) {
    return "length_m must be in [" + mmvo::FormatShortest(shortest) + ", 500] for shape " +
           ShapeName(shape) + " (legs of at least min_leg_m)";
  }
  if (movers < 0 || movers > 50) return "movers must be in [0, 50]";
  if (!(clearance_m >= 0 && sample_s > 0)) return "clearance_m >= 0 and sample_s > 0 expected";
  if (attempts_per_mover < 1 || layout_attempts < 1) return "attempts must be >= 1";
  if (!(robot_speed_mps > 0.05 && robot_speed_mps <= 3)) return "robot_speed_mps in (0.05, 3]";
  return "";
}

std::string GeneratedScenario::Yaml(const std::string& command) const {
  std::ostringstream out;
  out << "# Written by: " << command << "\n";
  out << "# A generated scenario (docs/scenarios.md#generated-scenarios): the robot drives the\n"
         "# centre line of the corridor's legs; every mover was placed clear of the walls, the\n"
         "# robot and the other movers at every 0.05 s, and the whole checked as mmvo simulate\n"
         "# checks it.\n";
  for (const std::string& line : layout) out << "#   " << line << "\n";
  for (const GeneratedMover& m : movers) {
    out << "#   mover " << m.id << " (" << KindName(m.kind) << "): " << m.summary << "\n";
  }
  out << ScenarioToYaml(scenario);
  return out.str();
}

GeneratedScenario GenerateScenario(const GenerateOptions& options,
                                   const std::function<void(int, int)>& progress) {
  mmvo::CheckOptions(options, "generate options");
  const std::vector<MoverKind> kinds = KindsOf(options);
  Draw draw(options.seed);
  std::string failure;
  for (int layout = 0; layout < options.layout_attempts; ++layout) {
    Attempt attempt = TryLayout(options, kinds, draw, progress);
    if (!attempt.generated) {
      failure = attempt.failure;
      continue;
    }
    GeneratedScenario& g = *attempt.generated;
    Scenario& s = g.scenario;
    s.name = "generated_" + ShapeName(options.shape) + "_seed" + std::to_string(options.seed);
    s.description = "Generated: " + ShapeName(options.shape) + "-shaped corridor, " +
                    mmvo::FormatShortest(options.length_m) + " m path, " +
                    std::to_string(options.movers) + " movers (seed " +
                    std::to_string(options.seed) + ")";
    // What Simulate would refuse is refused here: the floor checks and the Bullet sweep.
    try {
      FrameSource check(s, /*render=*/false);
    } catch (const std::exception& e) {
      failure = std::string("the simulator's checks refused it: ") + e.what();
      continue;
    }
    return std::move(g);
  }
  throw std::runtime_error("generate: no layout of " + std::to_string(options.layout_attempts) +
                           " had room (last: " + failure +
                           "); try fewer movers, a longer path or wider corridors");
}

}  // namespace sim
