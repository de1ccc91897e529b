#include "sim/render/sensor.h"

#include <algorithm>
#include <cmath>

#include "sim/render/random.h"

namespace sim {

namespace {

constexpr int kEncodeSteps = 65536;
constexpr int kQuantileBits = 12;
constexpr int kLanes = Sensor::kBatchLanes;

// Float offset of a pixel centre from the principal point, as Vignetting computes it.
float CentreOffset(int x, double c) { return float(x + 0.5 - c); }

// Expose's noise draws for the lanes: one hash per pixel, picking a shot and a read quantile.
// Scalar on purpose: AVX2 has no 64-bit multiply, and the vectorised hash (emulated multiply)
// and AVX2 gathers of the table were both slower on the project's machine.
[[gnu::optimize("no-tree-vectorize")]] void NoiseLanes(uint64_t noise_key, uint64_t width,
                                                       const int32_t* x, const int32_t* y,
                                                       const float* quantiles, float* shot,
                                                       float* read) {
  constexpr uint64_t kQuantileMask = (1u << kQuantileBits) - 1;
  for (int i = 0; i < kLanes; ++i) {
    const uint64_t h = Mix64(noise_key ^ (uint64_t(y[i]) * width + uint64_t(x[i])));
    shot[i] = quantiles[h & kQuantileMask];
    read[i] = quantiles[(h >> 32) & kQuantileMask];
  }
}

// Expose's arithmetic after the table and noise lookups, over the lanes.
struct ExposeLanes {
  alignas(64) float radiance[kLanes], dx2[kLanes], dy2[kLanes];
  alignas(64) float shot[kLanes], read[kLanes];
  alignas(64) int32_t code[kLanes];  // index into the encoding table
};

[[gnu::target_clones("avx2", "default")]] void ExposeArithmetic(ExposeLanes& lanes, float gain,
                                                                float vignetting, float inv_corner2,
                                                                bool noise, float full_well,
                                                                float read_noise) {
  for (int i = 0; i < kLanes; ++i) {
    const float vig = 1.0f - vignetting * (lanes.dx2[i] + lanes.dy2[i]) * inv_corner2;
    float signal = std::max(0.0f, lanes.radiance[i] * gain * vig);
    if (noise) {
      const float electrons = std::min(signal, 1.5f) * full_well;
      signal = (electrons + std::sqrt(electrons) * lanes.shot[i] + read_noise * lanes.read[i]) /
               full_well;
    }
    const float clamped = std::clamp(signal, 0.0f, 1.0f);
    lanes.code[i] = int32_t(clamped * kEncodeSteps + 0.5f);
  }
}

float Sq(float x) { return x * x; }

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
  for (int x = 0; x < camera.width; ++x) dx2_.push_back(Sq(CentreOffset(x, camera.cx)));
  for (int y = 0; y < camera.height; ++y) dy2_.push_back(Sq(CentreOffset(y, camera.cy)));
  normal_quantiles_.resize(1 << kQuantileBits);
  for (int i = 0; i < (1 << kQuantileBits); ++i) {
    normal_quantiles_[i] = float(NormalQuantile((i + 0.5) / (1 << kQuantileBits)));
  }
}

float Sensor::Vignetting(int x, int y) const {
  const float dx = CentreOffset(x, camera_.cx), dy = CentreOffset(y, camera_.cy);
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

[[gnu::target_clones("avx2", "default")]] void Sensor::ExposeBlock(const float* radiance, int bx,
                                                                   int by, uint64_t noise_key,
                                                                   uint8_t* value) const {
  ExposeLanes lanes;
  alignas(64) int32_t x[kLanes], y[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    x[i] = std::min(bx + (i & 3), camera_.width - 1);
    y[i] = std::min(by + (i >> 2), camera_.height - 1);
  }
  float column_dx2[4], row_dy2[4];  // the block's 4 columns and 4 rows
  for (int k = 0; k < 4; ++k) column_dx2[k] = dx2_[x[k]], row_dy2[k] = dy2_[y[4 * k]];
  for (int i = 0; i < kLanes; ++i) {
    lanes.radiance[i] = radiance[i];
    lanes.dx2[i] = column_dx2[i & 3], lanes.dy2[i] = row_dy2[i >> 2];
  }
  if (camera_.noise) {
    NoiseLanes(noise_key, uint64_t(camera_.width), x, y, normal_quantiles_.data(), lanes.shot,
               lanes.read);
  }
  ExposeArithmetic(lanes, float(camera_.exposure_gain), float(camera_.vignetting), inv_corner2_,
                   camera_.noise, full_well_, read_noise_);
  for (int i = 0; i < kLanes; ++i) value[i] = encode_[lanes.code[i]];
}

}  // namespace sim
