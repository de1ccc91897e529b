// Stage timings (run.json, mmvo bench run): milliseconds of steady-clock time since a start.
#pragma once

#include <chrono>

namespace mmvo {

inline double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace mmvo
