// A seeded scenario generator (`mmvo generate`): a corridor of a given shape (straight, L, S or
// U) with leg lengths, widths, textures and props drawn within stated ranges, the robot driving
// its centre line, and movers of the asked kinds placed where the robot will see them. Movers
// are drawn one at a time and kept only when their footprints stay clear of the walls, the
// robot and every mover placed before at every sampled time (clearance.h); the result is then
// checked as `mmvo simulate` checks every scenario (floor geometry and the Bullet sweep), so
// what the generator returns simulates. Same options, same scenario. docs/scenarios.md
// describes the layout and the ranges.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sim {

enum class CorridorShape { kStraight, kL, kS, kU };
enum class MoverKind { kLead, kCrossing, kOncoming, kSquare, kRotate, kStopAndGo, kPhysics };

// Names as on the command line ("straight", "L", "S", "U"; "lead", "crossing", ...); the
// parsers throw std::invalid_argument naming the known values.
std::string ShapeName(CorridorShape shape);
CorridorShape ParseShape(const std::string& name);
std::string KindName(MoverKind kind);
MoverKind ParseKind(const std::string& name);
const std::vector<MoverKind>& AllMoverKinds();

struct GenerateOptions {
  CorridorShape shape = CorridorShape::kL;
  double length_m = 25;  // the robot's path along the corridor's centre line [m]
  int movers = 1;        // [count]
  // The kinds of the movers, used in turn (mover i is kinds[i % size]); empty: all kinds.
  std::vector<MoverKind> kinds;
  uint64_t seed = 1;             // every draw (layout, textures, movers, the sensor noise seed)
  double min_width_m = 2.2;      // corridor widths, per leg [m]
  double max_width_m = 3.0;      // [m]
  double min_leg_m = 4;          // shortest leg of the robot's path [m]
  double clearance_m = 0.15;     // kept between any two bodies and from the walls [m]
  double sample_s = 0.05;        // sampling period of the clearance check [s]
  int attempts_per_mover = 300;  // candidates tried per mover before giving up [count]
  int layout_attempts = 20;      // layouts tried when a mover finds no room in one [count]
  double robot_speed_mps = 0.5;  // cruise speed of the robot (the paper's) [m/s]
  std::string Check() const;     // empty when valid
};

// What a generated mover is, for the scenario's header comment.
struct GeneratedMover {
  int id = 0;
  MoverKind kind = MoverKind::kLead;
  std::string summary;  // e.g. "crosses the corridor at 12.3 m of the path, 0.6 m/s"
};

struct GeneratedScenario {
  Scenario scenario;
  std::vector<std::string> layout;  // one line per leg and hall, for the header comment
  std::vector<GeneratedMover> movers;
  // The commented YAML file: a header naming `command`, the layout and the movers, then the
  // resolved scenario (ScenarioToYaml).
  std::string Yaml(const std::string& command) const;
};

// Throws std::invalid_argument for invalid options and std::runtime_error when no layout of
// layout_attempts has room for every mover (the message says which mover and why);
// `progress(placed, all)` after each mover, may be empty.
GeneratedScenario GenerateScenario(const GenerateOptions& options,
                                   const std::function<void(int, int)>& progress = {});

}  // namespace sim
