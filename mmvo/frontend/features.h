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
  // Focus regions (a far, small mover's box, from the previous frame's labels): corners at a
  // lower threshold on a finer grid, on top of the frame's own. A small mover then keeps
  // enough features to be tracked where the frame's grid gives it one cell or two.
  int focus_fast_threshold = 7;  // FAST threshold inside focus regions [grey levels]
  int focus_cell_px = 8;         // their bucketing cell edge [px]
  int focus_max_per_cell = 2;    // corners per focus cell, the frame's own counted [count]
  std::string Check() const;     // empty when valid
};

// A pixel rectangle [x0, x1) x [y0, y1) of the image.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const PixelRect&) const = default;
};

struct Feature {
  double u = 0, v = 0;  // pixel coordinates, pixel (i, j) centred at (i + 0.5, j + 0.5)
  float response = 0;   // FAST score
};

struct DetectionResult {
  std::vector<Feature> features;  // the frame's own, then the focus regions' (the last
  int focus_features = 0;         // focus_features of them)
  int threshold_used = 0;         // FAST threshold of the final pass
};

// The frame's corners, then (when `focus` is given) the focus regions' extra ones: corners at
// options.focus_fast_threshold not already kept, strongest first, while their focus cell holds
// fewer than focus_max_per_cell. The frame's own come first, in the same order as without.
DetectionResult DetectFeatures(const Image8& image, const FeatureOptions& options = {},
                               const std::vector<PixelRect>& focus = {});

}  // namespace mmvo
