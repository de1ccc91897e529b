// The vocabulary of the scenario YAML shared by the reader, the writer and the docs: enum
// spellings, the type-dependent defaults of props, and the key tables of docs/scenarios.md.
// The keys themselves are in the field tables (scenario_fields.h).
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

// A prop of a type with that type's defaults (a door is 0.9 x 2.05 m of wood, a pillar spans
// the corridor's height, ...); everything else from Prop's own defaults.
Prop PropDefaults(Prop::Type type, double corridor_height_m);

// Doors and pillars stand on the floor: unless given, their elevation is half their height.
bool StandsOnFloor(Prop::Type type);

// The key tables of docs/scenarios.md, generated from the field tables: one markdown table
// (header and a row per key: key path, type, unit, default, range, meaning) per section.
struct KeyTable {
  std::string section;
  std::string markdown;
};
std::vector<KeyTable> ScenarioKeyTables();

}  // namespace sim
