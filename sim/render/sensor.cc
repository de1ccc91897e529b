#include "sim/render/sensor.h"

#include <algorithm>
#include <cmath>

#include "sim/render/random.h"

namespace sim {

Sensor::Sensor(const CameraModel& camera, uint64_t seed) : camera_(camera) {
  const float dx = float(std::max(camera.cx, camera.width - camera.cx));
  const float dy = float(std::max(camera.cy, camera.height - camera.cy));
  inv_corner2_ = 1.0f / (dx * dx + dy * dy);
  inv_gamma_ = float(1.0 / camera.gamma);
  (void)seed;
}

float Sensor::Vignetting(int x, int y) const {
  const float dx = float(x + 0.5 - camera_.cx), dy = float(y + 0.5 - camera_.cy);
  return 1.0f - float(camera_.vignetting) * (dx * dx + dy * dy) * inv_corner2_;
}

uint8_t Sensor::Expose(float radiance, int x, int y, uint64_t view_key) const {
  float signal = std::max(0.0f, radiance * float(camera_.exposure_gain) * Vignetting(x, y));
  if (camera_.noise) {
    const float full_well = float(camera_.full_well_e);
    const float electrons = std::min(signal, 1.5f) * full_well;
    float g0, g1;
    Gaussian2(
        HashKey(view_key, uint64_t(RandomPurpose::kSensorNoise), uint64_t(y) * camera_.width + x),
        g0, g1);
    signal = (electrons + std::sqrt(electrons) * g0 + float(camera_.read_noise_e) * g1) / full_well;
  }
  const float encoded = std::pow(std::clamp(signal, 0.0f, 1.0f), inv_gamma_);
  return uint8_t(std::lround(encoded * 255.0f));
}

}  // namespace sim
