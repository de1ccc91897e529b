// One rectified stereo pair turned into what tracking needs: left-image corners with
// descriptors, their stereo match (right u, 3D point in the left optical frame, depth sigma)
// where one was found, and a grid for radius queries.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mmvo/frontend/descriptor.h"
#include "mmvo/frontend/features.h"
#include "mmvo/frontend/stereo_matcher.h"

namespace mmvo {

struct FrameFeature {
  Vec2 pixel;               // left image (u, v) [px], pixel centres at +0.5
  double u_right = -1;      // right image u [px] when stereo matched, else negative
  Vec3 point_cam{0, 0, 0};  // left optical frame [m], valid when HasStereo()
  double sigma_z_m = 0;     // depth standard deviation [m], valid when HasStereo()
  Descriptor descriptor{};
  bool HasStereo() const { return u_right >= 0; }
};

// Buckets of feature indices for "which features lie within r px of (u, v)".
class FeatureGrid {
 public:
  FeatureGrid() = default;
  FeatureGrid(const std::vector<FrameFeature>& features, int width, int height, int cell_px);
  // Indices of features with |du| <= r and |dv| <= r (a square window), ascending.
  void Query(const Vec2& pixel, double radius_px, const std::vector<FrameFeature>& features,
             std::vector<int>* indices) const;
  // Calls visit(i) for every feature in the cells that cover the square window of radius r
  // about `pixel` (a superset of the window, in no particular order), without the sort.
  template <typename Visit>
  void ForEachNear(const Vec2& pixel, double radius_px, Visit&& visit) const;
  // Whether it was built on these features (a default-built grid holds none).
  bool Covers(const std::vector<FrameFeature>& features) const {
    return !cells_.empty() && feature_count_ == features.size();
  }

 private:
  int cell_px_ = 16, cols_ = 0, rows_ = 0;
  std::vector<std::vector<int>> cells_;
  size_t feature_count_ = 0;
};

// Always inlined: a caller built for a wider instruction set (descriptor_matcher.cc's POPCNT
// clone) then runs its visitor with those instructions.
template <typename Visit>
[[gnu::always_inline]] inline void FeatureGrid::ForEachNear(const Vec2& pixel, double radius_px,
                                                            Visit&& visit) const {
  if (cells_.empty()) return;
  const int x0 = std::max(0, int(std::floor((pixel.x() - radius_px) / cell_px_)));
  const int x1 = std::min(cols_ - 1, int(std::floor((pixel.x() + radius_px) / cell_px_)));
  const int y0 = std::max(0, int(std::floor((pixel.y() - radius_px) / cell_px_)));
  const int y1 = std::min(rows_ - 1, int(std::floor((pixel.y() + radius_px) / cell_px_)));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (const int i : cells_[size_t(cy) * cols_ + cx]) visit(i);
    }
  }
}

struct StereoFrame {
  int index = 0;      // frame number in the sequence
  double time_s = 0;  // capture time [s]
  int fast_threshold = 0;
  std::vector<FrameFeature> features;
  int focus_features = 0;  // the last this many features came from focus regions (a small
                           // mover's box): the static world's only where a label says so
  FeatureGrid grid;
  int StereoCount() const;
  bool FromFocus(size_t feature) const { return feature + focus_features >= features.size(); }
};

struct FrontendOptions {
  FeatureOptions features;
  StereoMatchOptions stereo;
  int grid_cell_px = 16;  // cell of the radius-query grid [px]
  std::string Check() const;
};

struct FrontendTimings {
  double detect_ms = 0, describe_ms = 0, stereo_ms = 0;
};

// Stateless apart from its fixed descriptor pattern: one per pipeline, no shared state.
class StereoFrontend {
 public:
  StereoFrontend(const StereoRig& rig, const FrontendOptions& options);
  // `focus`: regions where corners are also looked for at the lower threshold (DetectFeatures).
  StereoFrame Process(const Image8& left, const Image8& right, int index, double time_s,
                      FrontendTimings* timings = nullptr,
                      const std::vector<PixelRect>& focus = {}) const;
  const StereoRig& rig() const { return rig_; }

 private:
  StereoRig rig_;
  FrontendOptions options_;
  BriefExtractor brief_;
};

}  // namespace mmvo
