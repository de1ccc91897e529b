#include "mmvo/tracking/knn_labels.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

// Two bodies on a 0.1 m lattice: label 0 for x < 1 m, label 4 for x >= 1 m, every third point
// unlabelled (-1).
struct Lattice {
  std::vector<Vec3> points;
  std::vector<int> labels;
};

Lattice MakeLattice() {
  Lattice l;
  int n = 0;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 10; ++j) {
      l.points.push_back(Vec3(0.1 * i, 0.1 * j, 3.0));
      l.labels.push_back(n++ % 3 == 2 ? -1 : (i < 10 ? 0 : 4));
    }
  }
  return l;
}

TEST(KnnLabels, NewPointsTakeTheLabelOfTheirNeighbours) {
  const Lattice l = MakeLattice();
  const std::vector<int> found =
      KnnLabels(l.points, l.labels, {Vec3(0.42, 0.33, 3.0), Vec3(1.52, 0.47, 3.01)}, {});
  EXPECT_EQ(found, (std::vector<int>{0, 4}));
}

TEST(KnnLabels, FarOrSplitNeighbourhoodsGiveNoLabel) {
  const Lattice l = MakeLattice();
  KnnLabelOptions o;
  o.max_distance_m = 0.3;
  // 1 m in front of the lattice: no neighbour within 0.3 m.
  EXPECT_EQ(KnnLabels(l.points, l.labels, {Vec3(0.5, 0.5, 2.0)}, o), (std::vector<int>{-1}));
  // On the border between the bodies, with every neighbour needed to agree: no label.
  o.min_agreement = 1.0;
  EXPECT_EQ(KnnLabels(l.points, l.labels, {Vec3(0.95, 0.45, 3.0)}, o), (std::vector<int>{-1}));
  EXPECT_EQ(KnnLabels({}, {}, {Vec3(0, 0, 1)}, {}), (std::vector<int>{-1}));
}

TEST(KnnLabels, UnlabelledPointsNeverVote) {
  // The query's nearest points are all unlabelled; the labelled ones are farther than 0.3 m.
  const std::vector<Vec3> points = {Vec3(0, 0, 1), Vec3(0.01, 0, 1), Vec3(0, 0.01, 1),
                                    Vec3(1, 0, 1), Vec3(1, 0.1, 1),  Vec3(1.1, 0, 1)};
  const std::vector<int> labels = {-1, -1, -1, 2, 2, 2};
  EXPECT_EQ(KnnLabels(points, labels, {Vec3(0, 0, 1)}, {}), (std::vector<int>{-1}));
  EXPECT_EQ(KnnLabels(points, labels, {Vec3(1.05, 0.05, 1)}, {}), (std::vector<int>{2}));
  EXPECT_THROW(KnnLabels(points, {1}, {}, {}), std::invalid_argument);
  KnnLabelOptions bad;
  bad.min_votes = 6;
  EXPECT_NE(bad.Check(), "");
}

TEST(KnnLabels, FarPointsAskAWiderNeighbourhood) {
  // Labelled points 0.5 m apart at 8 m depth: one within a fixed 0.3 m, three within
  // 0.3 + 0.05 x 8 = 0.7 m.
  std::vector<Vec3> points;
  for (int i = 0; i < 5; ++i) points.push_back(Vec3(0.5 * i, 0, 8));
  const std::vector<int> labels(5, 6);
  KnnLabelOptions o;
  o.max_distance_per_m = 0;
  EXPECT_EQ(KnnLabels(points, labels, {Vec3(1.0, 0.05, 8)}, o), (std::vector<int>{-1}));
  o.max_distance_per_m = 0.05;
  EXPECT_EQ(KnnLabels(points, labels, {Vec3(1.0, 0.05, 8)}, o), (std::vector<int>{6}));
}

TEST(ImageKnnLabels, FeaturesWithoutDepthTakeTheLabelAroundThemWhenUnanimous) {
  const std::vector<Vec2> pixels = {Vec2(100, 100), Vec2(104, 100), Vec2(100, 106), Vec2(200, 100),
                                    Vec2(206, 100)};
  const std::vector<int> labels = {0, 0, 0, 3, -1};
  KnnLabelOptions o;
  o.image_radius_px = 10;
  o.image_min_votes = 2;
  const std::vector<int> found = ImageKnnLabels(
      pixels, labels, {Vec2(102, 102), Vec2(203, 100), Vec2(150, 100), Vec2(152, 103)}, o);
  EXPECT_EQ(found[0], 0) << "three static neighbours";
  EXPECT_EQ(found[1], -1) << "one labelled neighbour only (the other has no label)";
  EXPECT_EQ(found[2], -1) << "nothing within 10 px";
  const std::vector<int> split =
      ImageKnnLabels({Vec2(0, 0), Vec2(4, 0), Vec2(2, 3)}, {0, 0, 5}, {Vec2(2, 1)}, o);
  EXPECT_EQ(split[0], -1) << "neighbours disagree";
}

}  // namespace
}  // namespace mmvo
