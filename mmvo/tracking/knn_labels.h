// Labels for new points (the paper's kNN): a stereo feature that continues no label takes the
// label most of its k nearest labelled points in 3D carry, when they lie close enough to share
// its body and agree enough. A feature without a stereo point has no 3D neighbours; it takes
// the label all its labelled neighbours in the image agree on, when there are enough of them.
#pragma once

#include <string>
#include <vector>

#include "mmvo/geometry/pose.h"

namespace mmvo {

struct KnnLabelOptions {
  int k = 5;                         // neighbours asked [count]
  double max_distance_m = 0.3;       // neighbours farther than this do not vote [m]
  double max_distance_per_m = 0.05;  // plus this much per metre of the query's depth: stereo
                                     // points grow sparse and uncertain with depth [m/m]
  double min_agreement = 0.6;        // the winning label's share of the voting neighbours [0..1]
  int min_votes = 3;                 // fewer voting neighbours: no label [count]
  double image_radius_px = 10;       // features without depth: neighbours in the image within this,
  int image_min_votes = 2;           // at least this many of them, all of one label [px], [count]
  std::string Check() const;         // empty when valid
};

// For each query point, the label of its neighbours among `points` (with `labels`, negative =
// no label, such points never vote) or -1. Deterministic: ties go to the lower label.
std::vector<int> KnnLabels(const std::vector<Vec3>& points, const std::vector<int>& labels,
                           const std::vector<Vec3>& queries, const KnnLabelOptions& options);

// The same in the image for features without depth: the label every labelled feature within
// image_radius_px agrees on, when there are at least image_min_votes of them; else -1.
std::vector<int> ImageKnnLabels(const std::vector<Vec2>& pixels, const std::vector<int>& labels,
                                const std::vector<Vec2>& queries, const KnnLabelOptions& options);

}  // namespace mmvo
