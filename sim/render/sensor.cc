#include "sim/render/sensor.h"

#include <algorithm>
#include <cmath>

#include "sim/render/random.h"

namespace sim {

namespace {

constexpr int kEncodeSteps = 65536;
constexpr int kQuantileBits = 12;

// Inverse of the standard normal CDF by bisection on erfc (once, at construction).
double NormalQuantile(double p) {
  double lo = -9, hi = 9;
  for (int i = 0; i < 80; ++i) {
    const double mid = (lo + hi) / 2;
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

}  // namespace

Sensor::Sensor(const CameraModel& camera)
    : camera_(camera),
      full_well_(float(camera.full_well_e)),
      read_noise_(float(camera.read_noise_e)) {
  const float dx = float(std::max(camera.cx, camera.width - camera.cx));
  const float dy = float(std::max(camera.cy, camera.height - camera.cy));
  inv_corner2_ = 1.0f / (dx * dx + dy * dy);
  encode_.resize(kEncodeSteps + 1);
  for (int i = 0; i <= kEncodeSteps; ++i) {
    encode_[i] =
        uint8_t(std::lround(255.0 * std::pow(double(i) / kEncodeSteps, 1.0 / camera.gamma)));
  }
  normal_quantiles_.resize(1 << kQuantileBits);
  for (int i = 0; i < (1 << kQuantileBits); ++i) {
    normal_quantiles_[i] = float(NormalQuantile((i + 0.5) / (1 << kQuantileBits)));
  }
}

float Sensor::Vignetting(int x, int y) const {
  const float dx = float(x + 0.5 - camera_.cx), dy = float(y + 0.5 - camera_.cy);
  return 1.0f - float(camera_.vignetting) * (dx * dx + dy * dy) * inv_corner2_;
}

uint8_t Sensor::Expose(float radiance, int x, int y, uint64_t noise_key) const {
  float signal = std::max(0.0f, radiance * float(camera_.exposure_gain) * Vignetting(x, y));
  if (camera_.noise) {
    const float electrons = std::min(signal, 1.5f) * full_well_;
    const uint64_t h = Mix64(noise_key ^ (uint64_t(y) * camera_.width + x));
    const float shot = normal_quantiles_[h & ((1u << kQuantileBits) - 1)];
    const float read = normal_quantiles_[(h >> 32) & ((1u << kQuantileBits) - 1)];
    signal = (electrons + std::sqrt(electrons) * shot + read_noise_ * read) / full_well_;
  }
  const float clamped = std::clamp(signal, 0.0f, 1.0f);
  return encode_[int(clamped * kEncodeSteps + 0.5f)];
}

}  // namespace sim
