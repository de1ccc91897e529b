// A seeded traffic generator for stress scenarios: boxes of random sizes and textures that
// patrol (back and forth) random straight stretches of the corridors, offset sideways, at
// random speeds, from random start times. Candidates are drawn one at a time and kept only
// when their footprint stays clear of the walls and of every body already placed (the robot
// included) at every sampled time, so the result is collision-free by construction; the
// scenario is then checked by the Bullet sweep as every scenario is.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "sim/scenario/scenario.h"

namespace sim {

struct TrafficOptions {
  int movers = 10;               // boxes to add [count]
  uint64_t seed = 1;             // sizes, textures, speeds, stretches, start times
  double min_edge_m = 0.3;       // footprint edges [m]
  double max_edge_m = 0.8;       // [m]
  double min_height_m = 0.5;     // [m]
  double max_height_m = 1.8;     // [m]
  double min_speed_mps = 0.2;    // [m/s]
  double max_speed_mps = 1.0;    // [m/s]
  double min_stretch_m = 1.0;    // patrolled length [m]
  double max_stretch_m = 6.0;    // [m]; the range narrows towards min_stretch_m as a box's
                                 // attempts fail (a crowded floor takes short patrols)
  double max_start_s = 10.0;     // start times in [0, this] [s]
  double clearance_m = 0.15;     // kept between any two bodies and from the walls [m]
  double sample_s = 0.05;        // sampling period of the clearance check [s]
  int attempts_per_mover = 400;  // candidates tried before giving up [count]
  int first_id = 101;         // instance id of the first box, then +1 (after the base's largest id)
  std::string Check() const;  // empty when valid
};

// `base` with options.movers boxes added (its own movers are kept and avoided). Throws
// std::runtime_error when a box cannot be placed within its attempts; `progress(placed, all)`
// after each box, may be empty.
Scenario GenerateTraffic(const Scenario& base, const TrafficOptions& options,
                         const std::function<void(int, int)>& progress = {});

}  // namespace sim
