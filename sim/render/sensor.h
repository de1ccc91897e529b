// The camera's sensor: vignetting, exposure, shot noise (Poisson, as a Gaussian with variance =
// electrons) and read noise, gamma encoding and 8-bit quantisation.
#pragma once

#include <cstdint>

#include "sim/scenario/scenario.h"

namespace sim {

class Sensor {
 public:
  Sensor(const CameraModel& camera, uint64_t seed);
  // 8-bit value of a pixel that received `radiance` (linear, 1 = white at unit gain).
  uint8_t Expose(float radiance, int x, int y, uint64_t view_key) const;
  // Relative illumination at a pixel (1 at the principal point).
  float Vignetting(int x, int y) const;

 private:
  CameraModel camera_;
  float inv_corner2_;
  float inv_gamma_;
};

}  // namespace sim
