// Direct lighting from the ceiling panels (no shadow rays: corridors are lit from above and
// shadows would double the ray cost; ambient stands in for inter-reflection). Lights are looked
// up in a 2D grid so a hit only visits the panels within reach.
#pragma once

#include <vector>

#include "sim/world/world.h"

namespace sim {

class LightGrid {
 public:
  LightGrid(const std::vector<PointLight>& lights, float ambient, float reach_m = 5.0f);
  // Irradiance (ambient + panels) at a point with a unit normal facing the viewer.
  float Irradiance(const Vec3f& point, const Vec3f& normal) const;
  // Irradiance at kBatchLanes points at once (points and unit normals as x, y, z arrays):
  // irradiance[i] equals Irradiance(point i, normal i) bit for bit. Lanes in one grid cell
  // share the loop over its panels, vectorised over the lanes.
  static constexpr int kBatchLanes = 16;
  void IrradianceBatch(const float* const point[3], const float* const normal[3],
                       float* irradiance) const;

 private:
  std::vector<PointLight> lights_;
  float ambient_;
  float reach2_;
  float inv_reach2_;
  float cell_m_ = 1.0f;
  float x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> cell_start_;  // CSR: lights of cell c are [start[c], start[c + 1])
  std::vector<uint32_t> cell_lights_;
};

}  // namespace sim
