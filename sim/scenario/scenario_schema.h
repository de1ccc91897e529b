// The vocabulary of the scenario YAML, shared by the reader and the writer so they cannot drift
// apart: enum spellings, the keys of each map, which keys apply to which script type or robot
// mode, and the type-dependent defaults of props. docs/scenarios.md lists the same.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sim {

template <class E>
using NameTable = std::vector<std::pair<std::string, E>>;

const NameTable<Prop::Type>& PropTypeNames();           // door, poster, notice_board, pillar
const NameTable<Robot::Mode>& RobotModeNames();         // follow_path, forward_back
const NameTable<MoverScript::Type>& ScriptTypeNames();  // path, lead, square, rotate, ...

// The spelling of an enum value in its table.
template <class E>
const std::string& NameOf(const NameTable<E>& table, E value) {
  for (const auto& [name, v] : table) {
    if (v == value) return name;
  }
  return table.front().first;  // unreachable for a complete table
}

// Keys of each YAML map, in the order the writer emits them.
namespace keys {
extern const std::vector<std::string> kScenario;
extern const std::vector<std::string> kFloorPlan;
extern const std::vector<std::string> kCorridor;
extern const std::vector<std::string> kOpenArea;
extern const std::vector<std::string> kProp;
extern const std::vector<std::string> kSkirting;
extern const std::vector<std::string> kLighting;
extern const std::vector<std::string> kTexture;
extern const std::vector<std::string> kCamera;
extern const std::vector<std::string> kLidar;
extern const std::vector<std::string> kRobot;
extern const std::vector<std::string> kMover;
extern const std::vector<std::string> kScript;  // every script key of every type
}  // namespace keys

// The robot keys that apply in a mode (all of keys::kRobot but the forward_back ones for
// follow_path).
std::vector<std::string> RobotKeys(Robot::Mode mode);

// The script keys that apply to a script type (type, start_s and end_s always apply).
std::vector<std::string> ScriptKeys(MoverScript::Type type);

// A prop of a type with that type's defaults (a door is 0.9 x 2.05 m of wood, a pillar spans
// the corridor's height, ...); everything else from Prop's own defaults.
Prop PropDefaults(Prop::Type type, double corridor_height_m);

// Doors and pillars stand on the floor: unless given, their elevation is half their height.
bool StandsOnFloor(Prop::Type type);

}  // namespace sim
