// Drawing helpers shared by the OSMesa views (include after a context is current).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "sim/world/world.h"

namespace sim::internal {

// Loads a 4x4 matrix (column-major doubles) into the current GL matrix mode.
void LoadMatrix(GLenum mode, const Eigen::Matrix4d& m);

// colour_of's value for a triangle that is not drawn.
constexpr uint32_t kSkip = 0xFFFFFFFFu;

// Draws a mesh's triangles placed by world_from_mesh, each in the RGB colour (0xRRGGBB) that
// colour_of(triangle) gives (kSkip: not drawn), flat, no lighting.
void DrawMesh(const Mesh& mesh, const Pose3& world_from_mesh,
              const std::function<uint32_t(size_t)>& colour_of);

}  // namespace sim::internal
