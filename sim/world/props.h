#pragma once

#include "sim/world/materials.h"

namespace sim {

// Adds every prop of the floor plan to the mesh. A single prop that does not stand on a wall
// (past a corner, in an opening) is an error naming its scenario line; repeats that would are
// left out.
void AddProps(const Scenario& scenario, const FloorOutline& outline, MaterialTable& materials,
              Mesh& mesh);

}  // namespace sim
