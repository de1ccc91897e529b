// The camera's sensor: vignetting, exposure, shot noise (Poisson, as a Gaussian with variance =
// electrons) and read noise, gamma encoding and 8-bit quantisation.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sim {

class Sensor {
 public:
  explicit Sensor(const CameraModel& camera);
  // 8-bit value of a pixel that received `radiance` (linear, 1 = white at unit gain).
  // noise_key: the view's noise stream (HashKey of seed, frame, camera and kSensorNoise).
  uint8_t Expose(float radiance, int x, int y, uint64_t noise_key) const;
  // Expose for a 4x4 block of pixels at (bx, by), row-major: value[i] equals
  // Expose(radiance[i], x, y, noise_key) bit for bit at x = bx + i % 4, y = by + i / 4 (clamped
  // into the image: the last blocks' spare lanes repeat its edge), vectorised over the lanes.
  static constexpr int kBatchLanes = 16;
  void ExposeBlock(const float* radiance, int bx, int by, uint64_t noise_key, uint8_t* value) const;
  // Relative illumination at a pixel (1 at the principal point).
  float Vignetting(int x, int y) const;

 private:
  CameraModel camera_;
  float inv_corner2_;
  float full_well_;
  float read_noise_;
  // Gamma encoding and quantisation of a signal in [0, 1], tabulated (std::pow per pixel cost
  // as much as the ray cast); 65536 steps keep dark values within 2 DN of the exact curve.
  std::vector<uint8_t> encode_;
  // Standard-normal quantiles at (i + 0.5) / N: a hash picks one, which costs a load instead of
  // Box-Muller's log, sqrt and sincos.
  std::vector<float> normal_quantiles_;
  // Vignetting's squared offsets from the principal point per column and row [px^2].
  std::vector<float> dx2_, dy2_;
};

}  // namespace sim
