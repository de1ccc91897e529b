// A texture stored as a periodic square tile with a full box-filtered mip pyramid, sampled
// trilinearly with the level chosen from the footprint: the band-limited core of every kind.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim/texture/texture.h"

namespace sim::texture_internal {

struct LaneLevels;

class MipTexture final : public Texture {
 public:
  // `base`: size * size albedo texels, row-major (rows along v), covering a square of side
  // `period_m` that repeats in u and v. `size` must be a power of two (at most 2^15).
  MipTexture(std::vector<float> base, int size, double period_m);

  // Trilinear: bilinear on the two levels whose texel sizes bracket the footprint, blended by
  // log2(footprint / texel); footprints below one base texel use the base level (magnified).
  float Sample(float u_m, float v_m, float footprint_m) const override;
  // The same values as Sample, with the level choice and the filter arithmetic done over
  // blocks of lanes (vectorised; AVX2 where the CPU has it) and only the texel loads per lane.
  void SampleBatch(int n, const float* u_m, const float* v_m, const float* footprint_m,
                   float* albedo) const override;
  // Sample at kLanes points, each of its own texture: albedo[i] equals
  // textures[i]->Sample(u_m[i], v_m[i], footprint_m[i]) bit for bit (the renderer's 16-ray
  // packets, whose rays hit different surfaces).
  static constexpr int kLanes = 16;
  static void SampleLanes(const MipTexture* const* textures, const float* u_m, const float* v_m,
                          const float* footprint_m, float* albedo);
  float MeanAlbedo() const override { return mean_; }

  int levels() const { return num_levels_; }
  int size() const { return levels_[0].size; }
  double period_m() const { return period_m_; }
  double texel_m() const { return period_m_ / size(); }
  // Stored texel of a level (x, y wrap), in [0, 1].
  float Texel(int level, int x, int y) const;

 private:
  struct Level {
    uint32_t offset = 0;  // first texel in texels_
    int32_t size = 1;     // texels per side
    int32_t mask = 0;     // size - 1: wrapping by bit mask, since sizes are powers of two
    float per_m = 1;      // texels per metre
  };
  float Bilinear(const Level& level, float u_m, float v_m) const;
  // SampleLanes for kLanes points of this texture (SampleBatch's blocks).
  void SampleOneTexture(const float* u_m, const float* v_m, const float* footprint_m,
                        float* albedo) const;
  // SampleLanes' level of lane i, or of every lane.
  void LaneLevel(int level, LaneLevels& lanes, int i) const;
  void BroadcastLevel(int level, LaneLevels& lanes) const;

  // 16 bits keep the faint variation of weakly textured kinds free of banding at half the
  // memory (and cache traffic) of floats.
  std::vector<uint16_t> texels_;
  std::array<Level, 16> levels_{};
  int num_levels_ = 0;
  double period_m_ = 1;
  float base_per_m_ = 1;  // base texels per metre
  float max_lod_ = 0;     // index of the 1x1 level
  float top_ = 0;         // the 1x1 level
  float mean_ = 0;
};

}  // namespace sim::texture_internal
