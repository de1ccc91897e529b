#include "mmvo/frontend/stereo_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "mmvo/io/stopwatch.h"

namespace mmvo {
FeatureGrid::FeatureGrid(const std::vector<FrameFeature>& features, int width, int height,
                         int cell_px)
    : cell_px_(cell_px),
      cols_((width + cell_px - 1) / cell_px),
      rows_((height + cell_px - 1) / cell_px),
      cells_(size_t(cols_) * rows_),
      feature_count_(features.size()) {
  for (int i = 0; i < int(features.size()); ++i) {
    const int cx = std::clamp(int(features[i].pixel.x()) / cell_px_, 0, cols_ - 1);
    const int cy = std::clamp(int(features[i].pixel.y()) / cell_px_, 0, rows_ - 1);
    cells_[size_t(cy) * cols_ + cx].push_back(i);
  }
}

void FeatureGrid::Query(const Vec2& pixel, double radius_px,
                        const std::vector<FrameFeature>& features,
                        std::vector<int>* indices) const {
  indices->clear();
  ForEachNear(pixel, radius_px, [&](int i) {
    const Vec2 delta = features[i].pixel - pixel;
    if (std::abs(delta.x()) <= radius_px && std::abs(delta.y()) <= radius_px) {
      indices->push_back(i);
    }
  });
  std::sort(indices->begin(), indices->end());
}

int StereoFrame::StereoCount() const {
  return int(std::count_if(features.begin(), features.end(),
                           [](const FrameFeature& f) { return f.HasStereo(); }));
}

std::string FrontendOptions::Check() const {
  if (std::string e = features.Check(); !e.empty()) return "features: " + e;
  if (std::string e = stereo.Check(); !e.empty()) return "stereo: " + e;
  if (features.border_px <= BriefExtractor::kRadius) {
    return "features.border_px must exceed the descriptor radius (" +
           std::to_string(BriefExtractor::kRadius) + " px)";
  }
  if (grid_cell_px < 4) return "grid_cell_px must be >= 4";
  return "";
}

StereoFrontend::StereoFrontend(const StereoRig& rig, const FrontendOptions& options)
    : rig_(rig), options_(options) {
  CheckOptions(options, "frontend options");
}

StereoFrame StereoFrontend::Process(const Image8& left, const Image8& right, int index,
                                    double time_s, FrontendTimings* timings,
                                    const std::vector<PixelRect>& focus) const {
  if (left.width != rig_.left.width || left.height != rig_.left.height ||
      right.width != left.width || right.height != left.height) {
    throw std::invalid_argument("StereoFrontend: image size does not match the calibration");
  }
  FrontendTimings local;
  auto start = std::chrono::steady_clock::now();
  DetectionResult detected = DetectFeatures(left, options_.features, focus);
  local.detect_ms = MsSince(start);

  start = std::chrono::steady_clock::now();
  const std::vector<Descriptor> descriptors = brief_.Compute(left, detected.features);
  local.describe_ms = MsSince(start);

  start = std::chrono::steady_clock::now();
  const std::vector<StereoMatch> stereo =
      MatchStereo(left, right, detected.features, rig_, options_.stereo);
  local.stereo_ms = MsSince(start);

  StereoFrame frame;
  frame.index = index;
  frame.time_s = time_s;
  frame.fast_threshold = detected.threshold_used;
  frame.focus_features = detected.focus_features;
  frame.features.resize(detected.features.size());
  for (size_t i = 0; i < detected.features.size(); ++i) {
    frame.features[i].pixel = Vec2(detected.features[i].u, detected.features[i].v);
    frame.features[i].descriptor = descriptors[i];
  }
  for (const StereoMatch& m : stereo) {
    FrameFeature& f = frame.features[m.feature];
    f.u_right = f.pixel.x() - m.disparity;
    f.point_cam = m.point.point_cam;
    f.sigma_z_m = m.point.sigma_z_m;
  }
  frame.grid = FeatureGrid(frame.features, left.width, left.height, options_.grid_cell_px);
  if (timings) *timings = local;
  return frame;
}

}  // namespace mmvo
