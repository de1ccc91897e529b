#include "mmvo/frontend/descriptor.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

namespace mmvo {

BriefExtractor::BriefExtractor() {
  // Isotropic Gaussian test locations (BRIEF's G II pattern), sigma = patch size / 5.
  std::mt19937 generator(0x42524945);  // "BRIE": the pattern's own fixed seed
  std::normal_distribution<double> offset(0.0, (2 * kRadius + 1) / 5.0);
  auto draw = [&] {
    return int8_t(std::clamp<int>(std::lround(offset(generator)), -kRadius, kRadius));
  };
  for (Pair& pair : pattern_) {
    do {
      pair = {draw(), draw(), draw(), draw()};
    } while (pair.x0 == pair.x1 && pair.y0 == pair.y1);
  }
}

std::vector<Descriptor> BriefExtractor::Compute(const Image8& image,
                                                const std::vector<Feature>& features) const {
  const cv::Mat mat(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat smooth;
  cv::GaussianBlur(mat, smooth, cv::Size(5, 5), 1.2, 1.2, cv::BORDER_REPLICATE);
  std::vector<Descriptor> descriptors(features.size());
  // The pattern as offsets from the centre pixel in the smoothed image's memory.
  const int stride = int(smooth.step[0]);
  std::array<std::pair<int, int>, 256> offsets;
  for (int bit = 0; bit < 256; ++bit) {
    const Pair& p = pattern_[bit];
    offsets[bit] = {p.y0 * stride + p.x0, p.y1 * stride + p.x1};
  }
  for (size_t i = 0; i < features.size(); ++i) {
    const int x = int(features[i].u), y = int(features[i].v);
    if (x < kRadius || y < kRadius || x >= image.width - kRadius || y >= image.height - kRadius) {
      throw std::invalid_argument("BriefExtractor: feature too close to the border");
    }
    const uint8_t* centre = smooth.ptr<uint8_t>(y) + x;
    Descriptor& d = descriptors[i];
    d.fill(0);
    for (int bit = 0; bit < 256; ++bit) {
      const uint64_t less = centre[offsets[bit].first] < centre[offsets[bit].second];
      d[bit >> 6] |= less << (bit & 63);
    }
  }
  return descriptors;
}

}  // namespace mmvo
