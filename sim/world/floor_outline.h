#pragma once

#include "sim/world/world.h"

namespace sim {

// The union of all corridors and open areas as closed loops (see FloorOutline).
FloorOutline BuildFloorOutline(const FloorPlan& plan);

}  // namespace sim
