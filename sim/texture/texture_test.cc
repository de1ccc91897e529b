#include "sim/texture/texture.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "sim/texture/generators.h"
#include "sim/texture/mip_texture.h"
#include "sim/texture/texture_probe.h"

namespace sim {
namespace {

using texture_internal::MipTexture;

const MipTexture& AsMip(const std::shared_ptr<const Texture>& texture) {
  return dynamic_cast<const MipTexture&>(*texture);
}

const texture_internal::KindInfo& Kind(const std::string& name) {
  for (const auto& kind : texture_internal::Kinds()) {
    if (kind.name == name) return kind;
  }
  throw std::invalid_argument(name);
}

// Mean and standard deviation of the base texels.
std::pair<double, double> BaseStats(const MipTexture& t) {
  double sum = 0, sum2 = 0;
  const int n = t.size();
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double a = t.Texel(0, x, y);
      sum += a;
      sum2 += a * a;
    }
  }
  const double mean = sum / (double(n) * n);
  return {mean, std::sqrt(std::max(0.0, sum2 / (double(n) * n) - mean * mean))};
}

TEST(TextureNames, ListsEveryKind) {
  for (const char* name : {"plaster", "concrete", "tiles", "carpet", "ceiling_tiles", "poster",
                           "noticeboard", "wood", "crate", "brick", "flat", "checker"}) {
    EXPECT_TRUE(IsTextureName(name)) << name;
  }
  EXPECT_EQ(TextureNames().size(), 12u);
  EXPECT_FALSE(IsTextureName("marble"));
}

TEST(MakeTexture, UnknownNameThrowsNamingIt) {
  try {
    MakeTexture({"marbel", 1});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'marbel'"), std::string::npos) << e.what();
  }
}

TEST(MakeTexture, BadOptionsThrow) {
  EXPECT_THROW(MakeTexture({"concrete", 1, 0.0}), std::invalid_argument);
  EXPECT_THROW(MakeTexture({"concrete", 1, 1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(MakeTexture({"concrete", 1, 1.0, 1.0, 1.5}), std::invalid_argument);
}

// Richness: FAST corners on the image of the texture seen flat-on from 1 m (2.9 mm / pixel).
class Richness : public ::testing::TestWithParam<const char*> {};

TEST_P(Richness, TexturedKindsGiveManyCorners) {
  for (uint64_t seed : {1, 7}) {
    const auto texture = MakeTexture({GetParam(), seed});
    const int corners = texture_probe::FastCorners(texture_probe::RenderFlat(*texture));
    std::printf("FAST corners %-12s seed %d: %d\n", GetParam(), int(seed), corners);
    EXPECT_GE(corners, 1000) << GetParam() << " seed " << seed;
    EXPECT_LE(corners, 8000) << GetParam() << ": salt noise, not a surface";
  }
}
INSTANTIATE_TEST_SUITE_P(Kinds, Richness,
                         ::testing::Values("poster", "noticeboard", "crate", "tiles", "carpet",
                                           "concrete"));

TEST(Richness, PlasterIsWeaklyTextured) {
  const auto texture = MakeTexture({"plaster", 1});
  const int corners = texture_probe::FastCorners(texture_probe::RenderFlat(*texture));
  std::printf("FAST corners plaster      seed 1: %d\n", corners);
  EXPECT_LT(corners, 300);
}

class EveryKind : public ::testing::TestWithParam<std::string> {};

// At a footprint of 1 m the sample averages most of a tile; at a footprint beyond the tile it
// is exactly the mean. Coarser footprints never add detail (the spread only falls).
TEST_P(EveryKind, LargeFootprintsAreBandLimited) {
  const auto texture = MakeTexture({GetParam(), 3});
  texture_internal::Rng rng(11);
  std::vector<double> spreads;
  for (float footprint : {0.002f, 0.02f, 0.2f, 1.0f}) {
    double sum = 0, sum2 = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const float a =
          texture->Sample(float(rng.Uniform(-5, 5)), float(rng.Uniform(-5, 5)), footprint);
      sum += a;
      sum2 += a * a;
      if (footprint == 1.0f) {
        EXPECT_NEAR(a, texture->MeanAlbedo(), 0.1) << GetParam();
      }
    }
    spreads.push_back(std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))));
    if (spreads.size() > 1) {
      EXPECT_LE(spreads.back(), spreads[spreads.size() - 2] + 1e-3)
          << GetParam() << " footprint " << footprint;
    }
  }
  EXPECT_LE(spreads.back(), 0.3 * spreads.front() + 1e-3) << GetParam();
  EXPECT_NEAR(texture->Sample(0.3f, 0.7f, 100.0f), texture->MeanAlbedo(), 1e-4);
}

// The batched lookup the renderer uses gives Sample's values bit for bit: random points and
// footprints over every level (below the base texel, octave middles and edges, beyond the tile,
// zero and NaN), in batches that fill and do not fill the 16 lanes.
TEST_P(EveryKind, BatchedSamplesEqualSingleOnes) {
  const auto texture = MakeTexture({GetParam(), 5});
  texture_internal::Rng rng(17);
  for (int n : {1, 7, 16, 37, 64}) {
    std::vector<float> u(n), v(n), footprint(n), albedo(n);
    for (int i = 0; i < n; ++i) {
      u[i] = float(rng.Uniform(-40, 40));
      v[i] = float(rng.Uniform(-40, 40));
      footprint[i] = float(std::exp2(rng.Uniform(-14, 4)));
    }
    footprint[0] = 0.0f;
    if (n > 1) footprint[1] = std::nanf("");
    if (n > 2) footprint[2] = 1e6f;
    texture->SampleBatch(n, u.data(), v.data(), footprint.data(), albedo.data());
    for (int i = 0; i < n; ++i) {
      const float single = texture->Sample(u[i], v[i], footprint[i]);
      EXPECT_EQ(std::bit_cast<uint32_t>(albedo[i]), std::bit_cast<uint32_t>(single))
          << GetParam() << " lane " << i << " of " << n << ": " << albedo[i] << " vs " << single
          << " at footprint " << footprint[i];
    }
  }
}

// Lanes of different textures (a packet across surfaces) give Sample's values bit for bit too,
// whether the lanes share a level or not.
TEST(MipTexture, LanesOfSeveralTexturesEqualSingleSamples) {
  const auto tiles = MakeTexture({"tiles", 1}), brick = MakeTexture({"brick", 2}),
             flat = MakeTexture({"flat", 3});
  const MipTexture* kinds[3] = {&AsMip(tiles), &AsMip(brick), &AsMip(flat)};
  texture_internal::Rng rng(23);
  for (int trial = 0; trial < 200; ++trial) {
    const MipTexture* textures[MipTexture::kLanes];
    alignas(64) float u[16], v[16], footprint[16], albedo[16];
    const float shared = float(std::exp2(rng.Uniform(-10, 2)));
    for (int i = 0; i < 16; ++i) {
      textures[i] = trial % 3 == 0 ? kinds[0] : kinds[int(rng.Uniform(0, 2.999))];
      u[i] = float(rng.Uniform(-20, 20)), v[i] = float(rng.Uniform(-20, 20));
      footprint[i] = trial % 2 ? shared : float(std::exp2(rng.Uniform(-12, 4)));
    }
    MipTexture::SampleLanes(textures, u, v, footprint, albedo);
    for (int i = 0; i < 16; ++i) {
      const float single = textures[i]->Sample(u[i], v[i], footprint[i]);
      ASSERT_EQ(std::bit_cast<uint32_t>(albedo[i]), std::bit_cast<uint32_t>(single))
          << "trial " << trial << " lane " << i;
    }
  }
}

// Sample(u) == Sample(u + period), and the base level has no seam: the jump between the last
// and the first column (row) is no larger than between neighbouring interior ones.
TEST_P(EveryKind, TileWrapsSeamlessly) {
  const auto texture = MakeTexture({GetParam(), 4, 1.5});
  const MipTexture& mip = AsMip(texture);
  const float period = float(mip.period_m());
  for (float footprint : {0.001f, 0.004f, 0.05f}) {
    for (float u : {0.013f, 0.41f, 1.7f}) {
      const float a = texture->Sample(u, 0.37f, footprint);
      EXPECT_NEAR(texture->Sample(u + period, 0.37f, footprint), a, 2e-4) << GetParam();
      EXPECT_NEAR(texture->Sample(u, 0.37f - period, footprint),
                  texture->Sample(u, 0.37f, footprint), 2e-4);
      EXPECT_NEAR(texture->Sample(u - 3 * period, 0.37f + period, footprint), a, 2e-4);
    }
  }
  // The seam jump is compared with the largest interior jump, as patterns with edges (grout,
  // checker squares) legitimately have their sharpest steps anywhere, including the seam.
  const int n = mip.size();
  if (n < 4) return;
  auto column_jump = [&](int x0, int x1) {
    double sum = 0;
    for (int y = 0; y < n; ++y) sum += std::abs(mip.Texel(0, x0, y) - mip.Texel(0, x1, y));
    return sum / n;
  };
  auto row_jump = [&](int y0, int y1) {
    double sum = 0;
    for (int x = 0; x < n; ++x) sum += std::abs(mip.Texel(0, x, y0) - mip.Texel(0, x, y1));
    return sum / n;
  };
  double interior_x = 0, interior_y = 0;
  for (int i = 0; i + 1 < n; ++i) {
    interior_x = std::max(interior_x, column_jump(i, i + 1));
    interior_y = std::max(interior_y, row_jump(i, i + 1));
  }
  EXPECT_LE(column_jump(n - 1, 0), interior_x + 1e-3) << GetParam();
  EXPECT_LE(row_jump(n - 1, 0), interior_y + 1e-3) << GetParam();
}

// Same spec, same texels, whatever the thread count; another seed, other texels.
TEST_P(EveryKind, DeterministicFromSpec) {
  const TextureSpec spec{GetParam(), 5, 1.0, 1.2, 0.0};
  const auto a = MakeTexture(spec);
  std::shared_ptr<const Texture> b;
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { b = MakeTexture(spec); });
  const MipTexture &ma = AsMip(a), &mb = AsMip(b);
  ASSERT_EQ(ma.size(), mb.size());
  bool identical = true;
  for (int y = 0; y < ma.size() && identical; ++y) {
    for (int x = 0; x < ma.size(); ++x) identical &= ma.Texel(0, x, y) == mb.Texel(0, x, y);
  }
  EXPECT_TRUE(identical) << GetParam();
  if (GetParam() == "flat" || GetParam() == "checker") return;  // nothing random in them
  TextureSpec other = spec;
  other.seed = 6;
  const auto c = MakeTexture(other);
  const MipTexture& mc = AsMip(c);
  int differing = 0;
  for (int i = 0; i < 1000; ++i) {
    differing += ma.Texel(0, 37 * i, 91 * i) != mc.Texel(0, 37 * i, 91 * i);
  }
  EXPECT_GT(differing, 500) << GetParam();
}

// By default the mean is the kind's nominal one; albedo > 0 sets it, scaling the pattern like a
// darker material; contrast scales the deviations from the mean.
TEST_P(EveryKind, AlbedoAndContrastActAsDocumented) {
  const auto nominal = MakeTexture({GetParam(), 2});
  const auto darker = MakeTexture({GetParam(), 2, 1.0, 1.0, 0.3});
  const auto flatter = MakeTexture({GetParam(), 2, 1.0, 0.5});
  const auto [mean, spread] = BaseStats(AsMip(nominal));
  const auto [dark_mean, dark_spread] = BaseStats(AsMip(darker));
  const auto [flat_mean, flat_spread] = BaseStats(AsMip(flatter));
  EXPECT_NEAR(nominal->MeanAlbedo(), mean, 1e-4);
  EXPECT_NEAR(mean, Kind(GetParam()).mean, 0.01) << GetParam();
  EXPECT_NEAR(dark_mean, 0.3, 0.01) << GetParam();
  EXPECT_NEAR(darker->MeanAlbedo(), dark_mean, 1e-4);
  EXPECT_NEAR(dark_spread, spread * 0.3 / mean, 0.1 * spread + 1e-4) << GetParam();
  EXPECT_NEAR(flat_mean, mean, 0.01) << GetParam();
  EXPECT_NEAR(flat_spread, 0.5 * spread, 0.1 * spread + 1e-4) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryKind, ::testing::ValuesIn(TextureNames()),
                         [](const auto& info) { return info.param; });

// Whatever the contrast, albedo stays physical: within [0.02, 0.98].
TEST(Contrast, ClampsAlbedo) {
  for (const char* name : {"poster", "concrete"}) {
    const auto texture = MakeTexture({name, 2, 1.0, 4.0});
    const MipTexture& harsh = AsMip(texture);
    float lo = 1, hi = 0;
    for (int i = 0; i < 20000; ++i) {
      const float a = harsh.Texel(0, 13 * i, 7 * i);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    EXPECT_NEAR(lo, 0.02f, 1e-4) << name;
    EXPECT_NEAR(hi, 0.98f, 1e-4) << name;
  }
}

// scale = 2 makes every feature twice as large.
TEST(Scale, StretchesFeatures) {
  for (const char* name : {"tiles", "poster"}) {
    const auto unit = MakeTexture({name, 9, 1.0});
    const auto doubled = MakeTexture({name, 9, 2.0});
    for (float u : {0.01f, 0.33f, 0.8f, 1.7f}) {
      EXPECT_NEAR(doubled->Sample(2 * u, 1.0f, 0.006f), unit->Sample(u, 0.5f, 0.003f), 1e-4);
    }
  }
}

// A 4 x 4 tile of 1 m texels: bilinear at texel centres returns texels, a footprint of two
// texels reads level 1 (2 x 2 box averages), footprints in between blend, coordinates wrap.
TEST(MipTexture, TrilinearOnAKnownPyramid) {
  std::vector<float> base(16);
  for (int i = 0; i < 16; ++i) base[i] = 0.05f * float(i);
  const MipTexture t(base, 4, 4.0);
  ASSERT_EQ(t.levels(), 3);
  EXPECT_NEAR(t.Sample(0.5f, 0.5f, 0.5f), base[0], 1e-4);
  EXPECT_NEAR(t.Sample(2.5f, 1.5f, 1.0f), base[6], 1e-4);
  EXPECT_NEAR(t.Sample(-0.5f, 0.5f, 0.5f), base[3], 1e-4);  // wraps in u
  EXPECT_NEAR(t.Sample(0.5f, 4.5f, 0.5f), base[0], 1e-4);   // wraps in v
  EXPECT_NEAR(t.Sample(1.0f, 1.0f, 0.5f), 0.25f * (base[0] + base[1] + base[4] + base[5]), 1e-4);
  const float level1 = 0.25f * (base[0] + base[1] + base[4] + base[5]);
  EXPECT_NEAR(t.Sample(1.0f, 1.0f, 2.0f), level1, 1e-4);
  EXPECT_NEAR(t.Texel(1, 0, 0), level1, 1e-4);
  const float blend = t.Sample(0.5f, 0.5f, 1.4142f);
  EXPECT_GT(blend, std::min(base[0], level1));
  EXPECT_LT(blend, std::max(base[0], level1));
  EXPECT_NEAR(t.Sample(0.5f, 0.5f, 4.0f), t.MeanAlbedo(), 1e-4);
  EXPECT_NEAR(t.MeanAlbedo(), 0.375f, 1e-6);
  EXPECT_THROW(MipTexture(base, 3, 4.0), std::invalid_argument);
}

TEST(KindDefaults, MeansSuitTheirSurfaces) {
  EXPECT_NEAR(Kind("plaster").mean, 0.65, 0.05);
  EXPECT_NEAR(Kind("concrete").mean, 0.5, 0.05);
  EXPECT_NEAR(Kind("crate").mean, 0.5, 0.03);
  for (const char* floor : {"tiles", "carpet"}) {
    EXPECT_GE(Kind(floor).mean, 0.35);
    EXPECT_LE(Kind(floor).mean, 0.5);
  }
}

TEST(Flat, IsUniform) {
  const auto t = MakeTexture({"flat", 8, 1.0, 1.0, 0.25});
  for (float f : {0.0f, 0.001f, 1.0f}) EXPECT_NEAR(t->Sample(3.1f, -7.2f, f), 0.25f, 1e-4);
  EXPECT_NEAR(t->MeanAlbedo(), 0.25f, 1e-6);
}

TEST(Checker, HasTenCentimetreSquares) {
  const auto t = MakeTexture({"checker", 1});
  const float dark = t->Sample(0.05f, 0.05f, 0.001f), light = t->Sample(0.15f, 0.05f, 0.001f);
  EXPECT_NEAR(std::abs(light - dark), 0.8f, 1e-3);
  EXPECT_NEAR(t->Sample(0.25f, 0.05f, 0.001f), dark, 1e-3);
  EXPECT_NEAR(t->Sample(0.15f, 0.15f, 0.001f), dark, 1e-3);
  EXPECT_NEAR(t->Sample(0.1f, 0.05f, 0.001f), 0.5f, 0.06);  // an edge averages both sides
}

}  // namespace
}  // namespace sim
