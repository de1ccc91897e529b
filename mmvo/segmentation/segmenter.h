// The interface every motion-segmentation method implements (the paper's permutation-
// preference method and the baselines), so the benchmark and `mmvo segment` treat them alike.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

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

// The methods by name, with default options: permutation (the paper's), sequential_ransac,
// j_linkage and t_linkage (baselines). Throws InputError naming the known methods for any other
// name.
std::unique_ptr<MotionSegmenter> MakeSegmenter(const std::string& name);
std::vector<std::string> SegmenterNames();

}  // namespace mmvo
