#include "sim/render/lighting.h"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

constexpr int kLanes = LightGrid::kBatchLanes;

// Irradiance's sum over one panel for the lanes of `lanes` (the others add nothing), with its
// arithmetic (and Eigen's order for the 3-vector dots, x + (y + z)), so the sums match.
[[gnu::target_clones("avx2", "default")]] void AddPanel(
    const PointLight& light, float reach2, float inv_reach2, const float* __restrict px,
    const float* __restrict py, const float* __restrict pz, const float* __restrict nx,
    const float* __restrict ny, const float* __restrict nz, const int32_t* __restrict lanes,
    float* __restrict e) {
  const float lx = light.position.x(), ly = light.position.y(), lz = light.position.z();
  const float intensity = light.intensity;
  alignas(64) float tz[kLanes], d2[kLanes], facing[kLanes];
  alignas(64) int32_t lit[kLanes];
  int32_t any = 0;
  for (int i = 0; i < kLanes; ++i) {
    const float tx = lx - px[i], ty = ly - py[i];
    tz[i] = lz - pz[i];
    d2[i] = tx * tx + (ty * ty + tz[i] * tz[i]);
    facing[i] = nx[i] * tx + (ny[i] * ty + nz[i] * tz[i]);
    // Irradiance's skip test, without branches (the inputs are finite).
    lit[i] = (lanes[i] != 0) & (d2[i] < reach2) & (tz[i] > 0) & (facing[i] > 0);
    any |= lit[i];
  }
  if (!any) return;  // out of reach, behind or below every lane (ceilings are never lit)
  for (int i = 0; i < kLanes; ++i) {
    const float w = 1.0f - d2[i] * inv_reach2;
    const float add = intensity * tz[i] * facing[i] * (w * w) / (d2[i] * d2[i]);
    e[i] += lit[i] ? add : 0.0f;
  }
}

}  // namespace

LightGrid::LightGrid(const std::vector<PointLight>& lights, float ambient, float reach_m)
    : lights_(lights),
      ambient_(ambient),
      reach2_(reach_m * reach_m),
      inv_reach2_(1.0f / (reach_m * reach_m)) {
  float x1 = 0, y1 = 0;
  x0_ = y0_ = 0;
  if (!lights_.empty()) {
    x0_ = x1 = lights_[0].position.x();
    y0_ = y1 = lights_[0].position.y();
  }
  for (const PointLight& l : lights_) {
    x0_ = std::min(x0_, l.position.x()), x1 = std::max(x1, l.position.x());
    y0_ = std::min(y0_, l.position.y()), y1 = std::max(y1, l.position.y());
  }
  x0_ -= reach_m, y0_ -= reach_m;
  nx_ = int((x1 + reach_m - x0_) / cell_m_) + 1;
  ny_ = int((y1 + reach_m - y0_) / cell_m_) + 1;
  const float cell_reach = reach_m + cell_m_ * 0.7072f;
  cell_start_.assign(size_t(nx_) * ny_ + 1, 0);
  for (int c = 0; c < nx_ * ny_; ++c) {
    const float cx = x0_ + (c % nx_ + 0.5f) * cell_m_, cy = y0_ + (c / nx_ + 0.5f) * cell_m_;
    for (uint32_t i = 0; i < lights_.size(); ++i) {
      const float dx = lights_[i].position.x() - cx, dy = lights_[i].position.y() - cy;
      if (dx * dx + dy * dy <= cell_reach * cell_reach) cell_lights_.push_back(i);
    }
    cell_start_[c + 1] = uint32_t(cell_lights_.size());
  }
}

float LightGrid::Irradiance(const Vec3f& p, const Vec3f& n) const {
  float e = ambient_;
  const int cx = int((p.x() - x0_) / cell_m_), cy = int((p.y() - y0_) / cell_m_);
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return e;
  const int c = cy * nx_ + cx;
  for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const PointLight& light = lights_[cell_lights_[k]];
    const Vec3f to_light = light.position - p;
    const float d2 = to_light.squaredNorm();
    const float facing = n.dot(to_light);
    if (d2 >= reach2_ || to_light.z() <= 0 || facing <= 0) continue;
    // cos_emit * cos_receive / d^2 = (to.z / d) (n . to / d) / d^2; no square root needed. The
    // smooth window fades a light out at the reach instead of popping.
    const float w = 1.0f - d2 * inv_reach2_;
    e += light.intensity * to_light.z() * facing * (w * w) / (d2 * d2);
  }
  return e;
}

}  // namespace sim

namespace sim {

[[gnu::target_clones("avx2", "default")]] void LightGrid::IrradianceBatch(
    const float* const point[3], const float* const normal[3], float* irradiance) const {
  alignas(64) int32_t cell[kLanes], lanes[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    irradiance[i] = ambient_;
    const int cx = int((point[0][i] - x0_) / cell_m_), cy = int((point[1][i] - y0_) / cell_m_);
    const bool inside = (cx >= 0) & (cy >= 0) & (cx < nx_) & (cy < ny_);
    cell[i] = inside ? cy * nx_ + cx : -1;
  }
  // One pass over the panels per distinct cell (a 4 x 4 pixel block mostly sees one).
  for (int first = 0; first < kLanes; ++first) {
    const int c = cell[first];
    if (c < 0) continue;
    for (int i = 0; i < kLanes; ++i) {
      lanes[i] = cell[i] == c;
      cell[i] = lanes[i] ? -1 : cell[i];
    }
    for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      AddPanel(lights_[cell_lights_[k]], reach2_, inv_reach2_, point[0], point[1], point[2],
               normal[0], normal[1], normal[2], lanes, irradiance);
    }
  }
}

}  // namespace sim
