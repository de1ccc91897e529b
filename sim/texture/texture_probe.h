// Test and tuning helpers (header-only; needs OpenCV, which sim_texture itself does not link):
// the image of a texture seen flat-on and its FAST corner count, the richness measure of the
// texture requirements.
#pragma once

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

#include "sim/texture/texture.h"

namespace sim::texture_probe {

// A 672 x 376 view of a surface 1 m from a camera with fx = 350 px: 2.9 mm per pixel.
struct FlatView {
  int width = 672;
  int height = 376;
  double m_per_px = 1.0 / 350.0;
  double u0_m = 0, v0_m = 0;  // surface point at the image's top-left corner
};

// 8-bit image of the albedo, gamma-encoded as a camera would store it: 255 * albedo^(1/2.2).
inline cv::Mat RenderFlat(const Texture& texture, const FlatView& view = {}) {
  cv::Mat image(view.height, view.width, CV_8UC1);
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const float a =
          texture.Sample(float(view.u0_m + (x + 0.5) * view.m_per_px),
                         float(view.v0_m + (y + 0.5) * view.m_per_px), float(view.m_per_px));
      image.at<uint8_t>(y, x) = uint8_t(std::lround(255.0 * std::pow(a, 1.0 / 2.2)));
    }
  }
  return image;
}

// FAST corners, threshold 20, non-maximum suppression on.
inline int FastCorners(const cv::Mat& image) {
  std::vector<cv::KeyPoint> keypoints;
  cv::FAST(image, keypoints, 20, true);
  return int(keypoints.size());
}

}  // namespace sim::texture_probe
