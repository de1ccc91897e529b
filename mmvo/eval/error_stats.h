// Shared pieces of the metrics: the RMS of error samples, the translation and angle of an error
// pose, and the paper's FAILED rule, so robot and object metrics use one definition of each.
#pragma once

#include <cmath>
#include <vector>

#include "mmvo/geometry/pose.h"

namespace mmvo::eval_internal {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kFailCoverage = 0.9;           // Table I: FAILED below 90 % coverage ...
constexpr double kFailDistanceFraction = 0.05;  // ... or position RMSE above 5 % of the distance

inline double Rms(const std::vector<double>& values) {
  if (values.empty()) return 0;
  double sum = 0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / values.size());
}

// Appends |t| of an error pose to `position` and its rotation angle [deg] to `angle`.
inline void AppendError(const Pose3& error, std::vector<double>& position,
                        std::vector<double>& angle) {
  position.push_back(error.translation().norm());
  angle.push_back(RotationAngle(error.linear()) * kRadToDeg);
}

inline bool Failed(double coverage, double rmse_position_m, double distance_m) {
  return coverage < kFailCoverage || rmse_position_m > kFailDistanceFraction * distance_m;
}

}  // namespace mmvo::eval_internal
