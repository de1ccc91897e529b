#include "mmvo/frontend/features.h"

#include <algorithm>
#include <map>
#include <opencv2/features2d.hpp>
#include <set>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

std::vector<Feature> Bucket(const std::vector<cv::KeyPoint>& corners, int width, int height,
                            const FeatureOptions& o) {
  const int cols = (width + o.cell_px - 1) / o.cell_px, rows = (height + o.cell_px - 1) / o.cell_px;
  std::vector<std::vector<const cv::KeyPoint*>> cells(size_t(cols) * rows);
  for (const cv::KeyPoint& k : corners) {
    const int x = int(k.pt.x), y = int(k.pt.y);
    if (x < o.border_px || y < o.border_px || x >= width - o.border_px ||
        y >= height - o.border_px) {
      continue;
    }
    cells[size_t(y / o.cell_px) * cols + x / o.cell_px].push_back(&k);
  }
  std::vector<Feature> kept;
  for (auto& cell : cells) {
    // Strongest first; ties broken by position so the result does not depend on input order.
    std::sort(cell.begin(), cell.end(), [](const cv::KeyPoint* a, const cv::KeyPoint* b) {
      if (a->response != b->response) return a->response > b->response;
      return a->pt.y != b->pt.y ? a->pt.y < b->pt.y : a->pt.x < b->pt.x;
    });
    for (int i = 0; i < std::min<int>(o.max_per_cell, cell.size()); ++i) {
      kept.push_back({cell[i]->pt.x + 0.5, cell[i]->pt.y + 0.5, cell[i]->response});
    }
  }
  return kept;
}

// The corners of one focus region, in image coordinates, clipped to the border.
std::vector<cv::KeyPoint> FocusCorners(const cv::Mat& image, const PixelRect& region,
                                       const FeatureOptions& o) {
  // FAST looks 3 px around a pixel: the region is read with that margin, kept without it.
  const int pad = 3;
  const int x0 = std::max(region.x0, o.border_px), y0 = std::max(region.y0, o.border_px);
  const int x1 = std::min(region.x1, image.cols - o.border_px);
  const int y1 = std::min(region.y1, image.rows - o.border_px);
  std::vector<cv::KeyPoint> corners;
  if (x1 <= x0 || y1 <= y0) return corners;
  const cv::Rect read(x0 - pad, y0 - pad, x1 - x0 + 2 * pad, y1 - y0 + 2 * pad);
  cv::FAST(image(read), corners, o.focus_fast_threshold, /*nonmaxSuppression=*/true);
  std::vector<cv::KeyPoint> inside;
  for (cv::KeyPoint k : corners) {
    k.pt.x += read.x;
    k.pt.y += read.y;
    if (k.pt.x >= x0 && k.pt.x < x1 && k.pt.y >= y0 && k.pt.y < y1) inside.push_back(k);
  }
  return inside;
}

// Adds the focus regions' corners to `kept` (see DetectFeatures).
void AddFocusCorners(const cv::Mat& image, const std::vector<PixelRect>& focus,
                     const FeatureOptions& o, std::vector<Feature>* kept) {
  const int cols = (image.cols + o.focus_cell_px - 1) / o.focus_cell_px;
  const auto cell_of = [&](double u, double v) {
    return size_t(int(v) / o.focus_cell_px) * cols + int(u) / o.focus_cell_px;
  };
  std::map<size_t, int> count;  // per focus cell: corners kept in it
  std::set<std::pair<int, int>> taken;
  for (const Feature& f : *kept) {
    ++count[cell_of(f.u, f.v)];
    taken.insert({int(f.u), int(f.v)});
  }
  std::vector<cv::KeyPoint> corners;
  for (const PixelRect& region : focus) {
    const std::vector<cv::KeyPoint> found = FocusCorners(image, region, o);
    corners.insert(corners.end(), found.begin(), found.end());
  }
  std::sort(corners.begin(), corners.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    if (a.response != b.response) return a.response > b.response;
    return a.pt.y != b.pt.y ? a.pt.y < b.pt.y : a.pt.x < b.pt.x;
  });
  for (const cv::KeyPoint& k : corners) {
    const double u = k.pt.x + 0.5, v = k.pt.y + 0.5;
    // Overlapping regions find a corner twice; the frame's own pass may have kept it.
    if (!taken.insert({int(u), int(v)}).second) continue;
    int& in_cell = count[cell_of(u, v)];
    if (in_cell >= o.focus_max_per_cell) continue;
    ++in_cell;
    kept->push_back({u, v, k.response});
  }
}

}  // namespace

std::string FeatureOptions::Check() const {
  if (fast_threshold < 1 || min_fast_threshold < 1 || min_fast_threshold > fast_threshold) {
    return "FAST thresholds must satisfy 1 <= min_fast_threshold <= fast_threshold";
  }
  if (cell_px < 4 || max_per_cell < 1) return "cell_px must be >= 4 and max_per_cell >= 1";
  if (min_features < 0 || border_px < 3) return "min_features must be >= 0 and border_px >= 3";
  if (focus_fast_threshold < 1 || focus_cell_px < 2 || focus_max_per_cell < 1) {
    return "focus_fast_threshold must be >= 1, focus_cell_px >= 2 and focus_max_per_cell >= 1";
  }
  return "";
}

DetectionResult DetectFeatures(const Image8& image, const FeatureOptions& options,
                               const std::vector<PixelRect>& focus) {
  CheckOptions(options, "feature options");
  const cv::Mat mat(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.pixels.data()));
  DetectionResult result;
  int threshold = options.fast_threshold;
  while (true) {
    std::vector<cv::KeyPoint> corners;
    cv::FAST(mat, corners, threshold, /*nonmaxSuppression=*/true);
    result.features = Bucket(corners, image.width, image.height, options);
    result.threshold_used = threshold;
    if (int(result.features.size()) >= options.min_features ||
        threshold == options.min_fast_threshold) {
      if (!focus.empty()) {
        const size_t own = result.features.size();
        AddFocusCorners(mat, focus, options, &result.features);
        result.focus_features = int(result.features.size() - own);
      }
      return result;
    }
    threshold = std::max(options.min_fast_threshold, int(threshold * 0.7));
  }
}

}  // namespace mmvo
