// Deduplicating material table: a texture is generated once per distinct spec.
#pragma once

#include <map>
#include <tuple>

#include "sim/world/world.h"

namespace sim {

class MaterialTable {
 public:
  // textures = false: materials without texels (for geometry only: checks, physics); the
  // texture names are still checked.
  explicit MaterialTable(bool textures = true) : textures_(textures) {}
  uint32_t Get(const TextureSpec& spec);
  uint32_t Emitter(float radiance);
  std::vector<Material> Take() { return std::move(materials_); }

 private:
  using Key = std::tuple<std::string, uint64_t, double, double, double>;
  std::map<Key, uint32_t> by_spec_;
  std::vector<Material> materials_;
  bool textures_ = true;
};

}  // namespace sim
