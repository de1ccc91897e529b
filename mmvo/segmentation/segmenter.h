// The interface every motion-segmentation method implements (the paper's permutation-
// preference method and the baselines), so the benchmark and `mmvo segment` treat them alike.
#pragma once

#include <span>
#include <string>

#include "mmvo/segmentation/correspondence.h"

namespace mmvo {

class MotionSegmenter {
 public:
  virtual ~MotionSegmenter() = default;
  virtual std::string name() const = 0;
  // Deterministic: the same input (in the same order) gives the same output.
  virtual Segmentation Segment(std::span<const Correspondence> correspondences) const = 0;
};

// Whether two labellings split the points the same way (labels renamed, outliers equal).
bool SamePartition(std::span<const int> a, std::span<const int> b);

}  // namespace mmvo
