// Corner features for stereo VO: OpenCV FAST with spatial bucketing (a grid, strongest corners
// per cell, so features spread over the image) and an adaptive threshold (lowered when too few
// corners survive, as the paper lowers its extraction threshold below 300 matches).
#pragma once

#include <string>
#include <vector>

#include "mmvo/io/image.h"

namespace mmvo {

struct FeatureOptions {
  int fast_threshold = 20;     // initial FAST intensity threshold [grey levels]
  int min_fast_threshold = 7;  // the adaptive threshold never goes below this
  int cell_px = 32;            // bucketing cell edge [px]
  int max_per_cell = 6;        // corners kept per cell (strongest first)
  int min_features = 800;      // fewer kept corners lower the threshold (x 0.7 per step)
  int border_px = 12;          // no corner closer to the border [px] (matching patches)
  std::string Check() const;   // empty when valid
};

struct Feature {
  double u = 0, v = 0;  // pixel coordinates, pixel (i, j) centred at (i + 0.5, j + 0.5)
  float response = 0;   // FAST score
};

struct DetectionResult {
  std::vector<Feature> features;
  int threshold_used = 0;  // FAST threshold of the final pass
};

DetectionResult DetectFeatures(const Image8& image, const FeatureOptions& options = {});

}  // namespace mmvo
