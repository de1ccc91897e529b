// Readers of the scenario's YAML sections, shared by the two parser files. Internal to
// sim/scenario; the public entry points are in scenario_yaml.h.
#pragma once

#include <string>

#include "sim/scenario/scenario.h"
#include "sim/scenario/yaml_fields.h"

namespace sim::internal {

// A texture given as a name ("plaster") or a map {name, seed, scale, contrast, albedo}; fields
// not given keep those of `spec` (the slot's defaults).
TextureSpec ReadTexture(const Value& value, TextureSpec spec);

// Reads `key` into *spec if present.
void ReadTextureKey(const MapReader& map, const std::string& key, TextureSpec* spec);

FloorPlan ReadFloorPlan(const Value& value);

}  // namespace sim::internal
