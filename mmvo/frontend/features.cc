#include "mmvo/frontend/features.h"

#include <algorithm>
#include <opencv2/features2d.hpp>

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

}  // namespace

std::string FeatureOptions::Check() const {
  if (fast_threshold < 1 || min_fast_threshold < 1 || min_fast_threshold > fast_threshold) {
    return "FAST thresholds must satisfy 1 <= min_fast_threshold <= fast_threshold";
  }
  if (cell_px < 4 || max_per_cell < 1) return "cell_px must be >= 4 and max_per_cell >= 1";
  if (min_features < 0 || border_px < 3) return "min_features must be >= 0 and border_px >= 3";
  return "";
}

DetectionResult DetectFeatures(const Image8& image, const FeatureOptions& options) {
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
      return result;
    }
    threshold = std::max(options.min_fast_threshold, int(threshold * 0.7));
  }
}

}  // namespace mmvo
