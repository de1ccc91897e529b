#include "mmvo/tracking/focus_regions.h"

#include <algorithm>
#include <cmath>

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string FocusOptions::Check() const {
  if (enabled != 0 && enabled != 1) return "enabled must be 0 or 1";
  if (max_features < 1) return "max_features must be >= 1";
  if (margin_px < 0 || margin_per_frame_px < 0) return "margins must be >= 0";
  if (hold_frames < 0) return "hold_frames must be >= 0";
  if (max_area_px2 <= 0) return "max_area_px2 must be > 0";
  return "";
}

FocusRegions::FocusRegions(const FocusOptions& options) : options_(options) {
  CheckOptions(options, "focus options");
}

void FocusRegions::Update(const StereoFrame& frame, const std::vector<int>& labels,
                          const std::set<int>& live, int width, int height) {
  if (!options_.enabled) return;  // Regions() is empty: nothing to remember
  frame_ = frame.index;
  width_ = width;
  height_ = height;
  std::map<int, std::vector<Vec2>> pixels;
  for (size_t f = 0; f < frame.features.size(); ++f) {
    if (live.count(labels[f])) pixels[labels[f]].push_back(frame.features[f].pixel);
  }
  for (const auto& [label, at] : pixels) {
    if (int(at.size()) > options_.max_features) {
      seen_.erase(label);  // a large body, for now
      continue;
    }
    Seen s{at[0].x(), at[0].y(), at[0].x(), at[0].y(), frame_};
    for (const Vec2& p : at) {
      s.u0 = std::min(s.u0, p.x());
      s.v0 = std::min(s.v0, p.y());
      s.u1 = std::max(s.u1, p.x());
      s.v1 = std::max(s.v1, p.y());
    }
    if ((s.u1 - s.u0) * (s.v1 - s.v0) > options_.max_area_px2) {
      seen_.erase(label);
      continue;
    }
    seen_[label] = s;
  }
  for (auto it = seen_.begin(); it != seen_.end();) {
    const bool held = frame_ - it->second.frame <= options_.hold_frames;
    it = live.count(it->first) && held ? std::next(it) : seen_.erase(it);
  }
}

std::vector<PixelRect> FocusRegions::Regions() const {
  std::vector<PixelRect> regions;
  if (!options_.enabled) return regions;
  for (const auto& [label, s] : seen_) {
    // The frame being detected is frame_ + 1: one frame of motion at least.
    const double margin = options_.margin_px + options_.margin_per_frame_px * (frame_ - s.frame);
    PixelRect r{std::max(0, int(std::floor(s.u0 - margin))),
                std::max(0, int(std::floor(s.v0 - margin))),
                std::min(width_, int(std::ceil(s.u1 + margin))),
                std::min(height_, int(std::ceil(s.v1 + margin)))};
    if (!r.Empty()) regions.push_back(r);
  }
  return regions;
}

}  // namespace mmvo
