// ns per Texture::Sample, for coherent (scanline) and incoherent (random) access at the
// footprint of a pixel 1 m away and of one 8 m away (a coarser mip level).
#include <benchmark/benchmark.h>

#include <vector>

#include "sim/texture/noise.h"
#include "sim/texture/texture.h"

namespace {

void BM_SampleScanline(benchmark::State& state) {
  const auto texture = sim::MakeTexture({"concrete", 1});
  const float footprint = float(state.range(0)) / 350.0f;  // range(0) = distance [m]
  float u = 0, v = 0.3f, sum = 0;
  for (auto _ : state) {
    sum += texture->Sample(u, v, footprint);
    u += footprint;
    if (u > 2.0f) u = 0, v += footprint;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleScanline)->Arg(1)->Arg(8);

void BM_SampleRandom(benchmark::State& state) {
  const auto texture = sim::MakeTexture({"concrete", 1});
  sim::texture_internal::Rng rng(7);
  std::vector<float> uv(2 * 4096);
  for (float& x : uv) x = float(rng.Uniform(-10.0, 10.0));
  const float footprint = float(state.range(0)) / 350.0f;
  size_t i = 0;
  float sum = 0;
  for (auto _ : state) {
    sum += texture->Sample(uv[i], uv[i + 1], footprint);
    i = (i + 2) & (uv.size() - 1);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleRandom)->Arg(1)->Arg(8);

void BM_Generate(benchmark::State& state) {
  const std::string name = sim::TextureNames()[state.range(0)];
  state.SetLabel(name);
  for (auto _ : state) benchmark::DoNotOptimize(sim::MakeTexture({name, 1}));
}
BENCHMARK(BM_Generate)->DenseRange(0, 11)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
