// texture_preview OUT_DIR [SEED]: renders every kind flat-on from 1 m (672 x 376, 2.9 mm per
// pixel) to OUT_DIR/<kind>.png and prints mean albedo, generation time and FAST corners.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "mmvo/io/image.h"
#include "sim/texture/texture.h"
#include "sim/texture/texture_probe.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [SEED]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  std::printf("%-14s %6s %8s %6s\n", "kind", "mean", "gen_ms", "fast");
  for (const std::string& name : sim::TextureNames()) {
    const auto start = std::chrono::steady_clock::now();
    const auto texture = sim::MakeTexture({name, seed});
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const cv::Mat image = sim::texture_probe::RenderFlat(*texture);
    mmvo::Image8 png(image.cols, image.rows);
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) png.at(x, y) = image.at<uint8_t>(y, x);
    }
    mmvo::WritePng(out / (name + ".png"), png);
    std::printf("%-14s %6.3f %8.1f %6d\n", name.c_str(), texture->MeanAlbedo(), ms,
                sim::texture_probe::FastCorners(image));
  }
  return 0;
}
