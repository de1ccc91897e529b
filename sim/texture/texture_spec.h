// A procedural texture by name and seed: what a scenario says of a surface. Dependency-free,
// so that the scenario (above) and the texture generators (sim/texture/texture.h) share it.
#pragma once

#include <cstdint>
#include <string>

namespace sim {

// The names are those of sim::TextureNames() (sim/texture/texture.h).
struct TextureSpec {
  std::string name = "plaster";  // texture generator
  uint64_t seed = 1;             // generator seed
  double scale = 1.0;            // feature size multiplier (2 = features twice as large)
  double contrast = 1.0;         // multiplies the deviation from the mean albedo
  double albedo = 0.0;           // mean albedo in (0, 1]; 0 = the generator's own default
};

}  // namespace sim
