// The corridor of a generated scenario (scenario_generator.h): the robot's path as legs joined
// at right angles in the asked shape, one straight corridor per leg, textures and props with
// the paper sequences' density, and a hall at the end for square movers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/generate/scenario_generator.h"
#include "sim/physics/clearance.h"
#include "sim/world/polyline.h"

namespace sim {

constexpr double kIntoHallM = 2.5;  // the robot's path runs this far into a hall [m]

// The corridor's layout: the robot's path (its legs joined at right-angle corners), the width
// of each leg's corridor and, for square movers, a hall at the end.
struct Layout {
  std::vector<Vec2> path;
  std::vector<double> width;  // per leg [m]
  std::optional<OpenArea> hall;
};

// The middle leg of S and U: long enough for the two parallel legs' corridors to stay apart.
double MiddleMin(const GenerateOptions& o);

// The path, the legs' widths and (with_hall) the hall; the hall is none when the other legs
// leave it no room.
Layout DrawLayout(const GenerateOptions& o, bool with_hall, Draw& draw);

// The corridors, props and hall of a layout; one line per leg and hall in `lines`.
FloorPlan BuildFloorPlan(const Layout& layout, Draw& draw, std::vector<std::string>* lines);

// printf of up to three numbers, for the header comment's lines.
std::string Format(const char* format, double a, double b = 0, double c = 0);

}  // namespace sim
