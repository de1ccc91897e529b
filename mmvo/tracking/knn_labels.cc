#include "mmvo/tracking/knn_labels.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nanoflann.hpp>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

template <class Point>
struct PointCloud {
  const std::vector<Point>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t axis) const { return (*points)[i][int(axis)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

template <class Point, int kDim>
using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud<Point>>,
                                        PointCloud<Point>, kDim, uint32_t>;

// The points with a label (>= 0) and their labels.
template <class Point>
void Labelled(const std::vector<Point>& points, const std::vector<int>& labels,
              std::vector<Point>* kept, std::vector<int>* kept_labels) {
  if (points.size() != labels.size()) {
    throw std::invalid_argument("KnnLabels: " + std::to_string(points.size()) + " points and " +
                                std::to_string(labels.size()) + " labels");
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (labels[i] >= 0) kept->push_back(points[i]), kept_labels->push_back(labels[i]);
  }
}

}  // namespace

std::string KnnLabelOptions::Check() const {
  if (k < 1) return "k must be >= 1";
  if (!(max_distance_m > 0)) return "max_distance_m must be > 0";
  if (!(min_agreement > 0 && min_agreement <= 1)) return "min_agreement must be in (0, 1]";
  if (min_votes < 1 || min_votes > k) return "min_votes must be in [1, k]";
  if (!(max_distance_per_m >= 0)) return "max_distance_per_m must be >= 0";
  if (!(image_radius_px > 0) || image_min_votes < 1) {
    return "image_radius_px must be > 0 and image_min_votes >= 1";
  }
  return "";
}

std::vector<int> KnnLabels(const std::vector<Vec3>& points, const std::vector<int>& labels,
                           const std::vector<Vec3>& queries, const KnnLabelOptions& o) {
  CheckOptions(o, "kNN label options");
  std::vector<Vec3> labelled;
  std::vector<int> label_of;
  Labelled(points, labels, &labelled, &label_of);
  std::vector<int> result(queries.size(), -1);
  if (labelled.empty()) return result;
  const PointCloud<Vec3> cloud{&labelled};
  Tree<Vec3, 3> tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const size_t wanted = std::min(labelled.size(), size_t(o.k));
  std::vector<uint32_t> found(wanted);
  std::vector<double> distance2(wanted);
  for (size_t q = 0; q < queries.size(); ++q) {
    const double radius = o.max_distance_m + o.max_distance_per_m * std::abs(queries[q].z());
    const double max2 = radius * radius;
    const size_t n = tree.knnSearch(queries[q].data(), wanted, found.data(), distance2.data());
    std::map<int, int> votes;
    int voting = 0;
    for (size_t i = 0; i < n; ++i) {
      if (distance2[i] > max2) continue;
      ++votes[label_of[found[i]]];
      ++voting;
    }
    if (voting < o.min_votes) continue;
    int best = -1, best_votes = 0;
    for (const auto& [label, count] : votes) {
      if (count > best_votes) best = label, best_votes = count;
    }
    if (best_votes >= o.min_agreement * voting) result[q] = best;
  }
  return result;
}

std::vector<int> ImageKnnLabels(const std::vector<Vec2>& pixels, const std::vector<int>& labels,
                                const std::vector<Vec2>& queries, const KnnLabelOptions& o) {
  CheckOptions(o, "kNN label options");
  std::vector<Vec2> labelled;
  std::vector<int> label_of;
  Labelled(pixels, labels, &labelled, &label_of);
  std::vector<int> result(queries.size(), -1);
  if (labelled.empty()) return result;
  const PointCloud<Vec2> cloud{&labelled};
  Tree<Vec2, 2> tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::vector<std::pair<uint32_t, double>> found;
  const nanoflann::SearchParams unsorted(32, 0, false);
  for (size_t q = 0; q < queries.size(); ++q) {
    found.clear();
    tree.radiusSearch(queries[q].data(), o.image_radius_px * o.image_radius_px, found, unsorted);
    if (int(found.size()) < o.image_min_votes) continue;
    const int label = label_of[found[0].first];
    const bool unanimous = std::all_of(found.begin(), found.end(), [&](const auto& item) {
      return label_of[item.first] == label;
    });
    if (unanimous) result[q] = label;
  }
  return result;
}

}  // namespace mmvo
